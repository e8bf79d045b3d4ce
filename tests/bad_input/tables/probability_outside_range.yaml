concern: probability_outside_range
doc: Bad-input case.
entries:
  - id: c1
    kind: constant
    doc: A criterion's limit.
    source: {document: b720b-model-report, table: 4}
    provenance: report
    value: 10.0
    unit: ft
    probability: {kind: average, outside_at_most: 95}
