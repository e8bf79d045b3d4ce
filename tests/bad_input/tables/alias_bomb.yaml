concern: alias_bomb
doc: Bad-input case.
entries:
  - id: t1
    kind: constant
    doc: &a A constant.
    source: {document: b720b-model-report, table: 4}
    provenance: report
    value: 0.01
    unit: 1/deg
  - id: t2
    kind: constant
    doc: *a
    source: {document: b720b-model-report, table: 4}
    provenance: report
    value: 0.01
    unit: 1/deg
