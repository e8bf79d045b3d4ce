concern: constant_out_of_domain
doc: Bad-input case.
entries:
  - id: g1
    kind: constant
    doc: A gain.
    source: {document: b720b-model-report, figure: 65}
    provenance: estimated
    basis: test
    reference: test
    value: 12.0
    min: 0.0
    max: 10.0
    unit: deg/deg
