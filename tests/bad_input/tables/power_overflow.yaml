concern: power_overflow
doc: Bad-input case.
entries:
  - id: f1
    kind: formula
    doc: A formula.
    source: {document: b720b-model-report, table: 6}
    provenance: report
    output: {name: c_m, unit: "1"}
    inputs:
      - {name: x, unit: "1", range: [0.0, 1.0]}
    expr: "x * 2.0 ** 10000"
