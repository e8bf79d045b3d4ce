concern: negative_power_of_zero
doc: Bad-input case.
entries:
  - id: f1
    kind: formula
    doc: A formula.
    source: {document: b720b-model-report, table: 6}
    provenance: report
    output: {name: c_m, unit: "1"}
    inputs:
      - {name: mach, unit: "1", range: [0.0, 0.4]}
    expr: "0.015 * mach ** -1"
