concern: sqrt_of_negative
doc: Bad-input case.
entries:
  - id: f1
    kind: formula
    doc: A formula.
    source: {document: b720b-model-report, table: 6}
    provenance: report
    output: {name: c_m, unit: "1"}
    inputs:
      - {name: x, unit: "1", range: [-1.0, 1.0]}
    expr: "sqrt(x)"
