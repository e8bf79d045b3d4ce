concern: evidence_not_a_band
doc: Bad-input case.
entries:
  - id: c1
    kind: constant
    doc: A constant.
    source: {document: public-facts.md, section: "11"}
    provenance: evidence
    value: 1.5
    unit: "1"
