concern: band_not_evidence
doc: Bad-input case.
entries:
  - id: b1
    kind: band
    quantity: L/D
    doc: A band.
    source: {document: public-facts.md, section: "11"}
    provenance: report
    unit: "1"
    lo: 6.5
    condition: {}
