concern: probability_kind_unknown
doc: Bad-input case.
entries:
  - id: c1
    kind: constant
    doc: A criterion's limit.
    source: {document: b720b-model-report, table: 4}
    provenance: report
    value: 10.0
    unit: ft
    probability: {kind: limits, outside_at_most: 1.0e-6}
