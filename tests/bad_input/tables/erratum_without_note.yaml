concern: erratum_without_note
doc: Bad-input case.
entries:
  - id: l1
    kind: linkage
    doc: A linkage.
    source: {document: b720b-model-report, table: 16}
    provenance: erratum
    unit: deg/deg
    numerator: [7.2, 6.72, 3.0, 2.0]
    denominator: [7.2, 3.29, 3.10, 1.88]
    stated: 2.06
