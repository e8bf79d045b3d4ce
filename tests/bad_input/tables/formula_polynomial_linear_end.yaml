concern: formula_polynomial_linear_end
doc: Bad-input case.
entries:
  - id: p3
    kind: formula
    doc: A polynomial end branch under linear extrapolation (the fit covers its branch only).
    source: {document: b720b-model-report, section: GENERAL DISCUSSION, text: standard atmospheric table}
    provenance: report
    output: {name: pressure, unit: psf}
    inputs:
      - {name: h, unit: ft, range: [0.0, 30000.0]}
    piecewise:
      on: h
      extrapolation: linear
      branches:
        - from: 0.0
          to: 30000.0
          expr: "2116.2 * (1.0 - 6.9e-6 * h) ** 5.2559"
          polynomial: {degree: 12, max_relative_error: 1.0e-15, basis: a bad-input case}
