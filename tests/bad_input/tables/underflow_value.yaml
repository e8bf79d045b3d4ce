concern: underflow_value
doc: Bad-input case.
entries:
  - id: t1
    kind: table
    doc: A table.
    source: {document: b720b-model-report, table: 10}
    provenance: report
    output: {name: c_l, unit: "1"}
    axes:
      - {name: alpha, unit: deg, breakpoints: [0.0, 4.0, 8.0], extrapolation: clamp}
    data: [0.1, 1e-400, 0.3]
