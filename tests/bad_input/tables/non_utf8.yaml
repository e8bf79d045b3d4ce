concern: non_utf8
doc: Bad ÿ byte.
entries: []
