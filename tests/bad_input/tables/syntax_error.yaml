concern: syntax_error
doc: Bad-input case.
entries:
  - id: t1
    kind: table
   doc: misindented
