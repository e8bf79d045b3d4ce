concern: formula_polynomial_two_inputs
doc: Bad-input case.
entries:
  - id: p2
    kind: formula
    doc: A polynomial branch that reads a second input.
    source: {document: b720b-model-report, section: GENERAL DISCUSSION, text: standard atmospheric table}
    provenance: report
    output: {name: temperature, unit: degR}
    inputs:
      - {name: h, unit: ft, range: [0.0, 30000.0]}
      - {name: delta_t, unit: degR, range: [-90.0, 90.0]}
    piecewise:
      on: h
      extrapolation: clamp
      branches:
        - from: 0.0
          to: 30000.0
          expr: "518.67 - 0.00356616 * h + delta_t"
          polynomial: {degree: 1, max_relative_error: 1.0e-15, basis: a bad-input case}
