concern: suffix_clash
doc: Bad-input case.
entries:
  - id: x
    kind: constant
    doc: A constant.
    source: {document: b720b-model-report, table: 4}
    provenance: report
    unit: deg
    value: 0.5
  - id: x_deg
    kind: constant
    doc: A constant.
    source: {document: b720b-model-report, table: 4}
    provenance: report
    unit: "1"
    value: 0.5
