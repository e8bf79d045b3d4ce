concern: huge_data
doc: Bad-input case.
entries:
  - id: t1
    kind: table
    doc: A table.
    source: {document: b720b-model-report, table: 10}
    provenance: report
    output: {name: c_l, unit: "1"}
    axes:
      - {name: alpha, unit: deg, breakpoints: [0.0, 1.0], extrapolation: linear}
    data: [1.7e308, -1.7e308]
