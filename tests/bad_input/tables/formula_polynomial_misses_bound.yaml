concern: formula_polynomial_misses_bound
doc: Bad-input case.
entries:
  - id: p1
    kind: formula
    doc: A power law whose polynomial's degree is too low for its bound.
    source: {document: b720b-model-report, section: GENERAL DISCUSSION, text: standard atmospheric table}
    provenance: report
    output: {name: pressure, unit: psf}
    inputs:
      - {name: h, unit: ft, range: [0.0, 30000.0]}
    piecewise:
      on: h
      extrapolation: clamp
      branches:
        - from: 0.0
          to: 30000.0
          expr: "2116.2 * (1.0 - 6.9e-6 * h) ** 5.2559"
          polynomial: {degree: 4, max_relative_error: 1.0e-15, basis: a bad-input case}
