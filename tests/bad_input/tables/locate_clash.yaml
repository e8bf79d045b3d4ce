concern: locate_clash
doc: Bad-input case.
entries:
  - id: spd
    kind: axis
    doc: An axis.
    source: {document: b720b-model-report, table: 10}
    provenance: report
    name: speed
    unit: kt
    breakpoints: [0.0, 100.0]
  - id: locate_spd
    kind: table
    doc: A table.
    source: {document: b720b-model-report, table: 10}
    provenance: report
    output: {name: c_l, unit: "1"}
    axes:
      - {name: alpha, unit: deg, breakpoints: [0.0, 4.0], extrapolation: clamp}
    data: [0.1, 0.2]
