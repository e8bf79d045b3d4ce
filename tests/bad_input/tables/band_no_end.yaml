concern: band_no_end
doc: Bad-input case.
entries:
  - id: b1
    kind: band
    quantity: L/D
    doc: A band.
    source: {document: public-facts.md, section: "11"}
    provenance: evidence
    unit: "1"
    condition: {gear: sideways}
