concern: band_hi_not_above_lo
doc: Bad-input case.
entries:
  - id: b1
    kind: band
    quantity: L/D
    doc: A band.
    source: {document: public-facts.md, section: "11"}
    provenance: evidence
    unit: "1"
    lo: 7.8
    hi: 6.5
    condition: {altitude_ft: 1500.0}
