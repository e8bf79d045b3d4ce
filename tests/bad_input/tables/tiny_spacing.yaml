concern: tiny_spacing
doc: Bad-input case.
entries:
  - id: t1
    kind: table
    doc: A table.
    source: {document: b720b-model-report, table: 10}
    provenance: report
    output: {name: c_l, unit: "1"}
    axes:
      - {name: alpha, unit: deg, breakpoints: [0.0, 5e-324], extrapolation: clamp}
    data: [0.1, 0.2]
