concern: newline_id
doc: Bad-input case.
entries:
  - id: "t1\n"
    kind: constant
    doc: A constant.
    source: {document: b720b-model-report, table: 4}
    provenance: report
    unit: "1"
    value: 0.5
