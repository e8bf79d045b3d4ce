concern: formula_polynomial_zero
doc: Bad-input case.
entries:
  - id: p4
    kind: formula
    doc: A polynomial branch whose expression is 0 inside it (a relative bound cannot hold there).
    source: {document: b720b-model-report, section: GENERAL DISCUSSION, text: standard atmospheric table}
    provenance: report
    output: {name: pressure, unit: psf}
    inputs:
      - {name: h, unit: ft, range: [-1000.0, 1000.0]}
    piecewise:
      on: h
      extrapolation: clamp
      branches:
        - from: -1000.0
          to: 1000.0
          expr: "2.0 * h"
          polynomial: {degree: 2, max_relative_error: 1.0e-15, basis: a bad-input case}
