concern: band_unknown_condition
doc: Bad-input case.
entries:
  - id: b1
    kind: band
    quantity: L/D
    doc: A band.
    source: {document: public-facts.md, section: "11"}
    provenance: evidence
    unit: "1"
    lo: 6.5
    hi: 7.8
    condition: {altitude_ft: 1500.0, airspeed_kt: 140.0}
