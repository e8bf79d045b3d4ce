concern: deep_nesting
doc: Bad-input case.
entries:
  - id: t1
    kind: constant
    doc: x
    source: {document: b720b-model-report, table: 4}
    provenance: report
    unit: "1"
    value: [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]
