concern: input_limits
doc: >-
  What the b720 command accepts on its command line and in the files it reads beyond a scenario
  or a campaign (a record b720 replay plays back, a --site): sanity bounds, not aircraft data,
  each far around what a real input can be, so that a typo or a file that is not a record is
  refused with a message naming it instead of being flown, sent to FlightGear or held in memory.
entries:
  - id: site_elevation_min
    kind: constant
    doc: Lowest threshold elevation b720 fly --site and b720 replay --site accept.
    source: {document: "b720 fly", text: "--site LAT_DEG,LON_DEG,ELEVATION_FT,TRUE_HEADING_DEG"}
    provenance: estimated
    basis: >-
      A sanity bound, not a geographic survey: the lowest airfield (Bar Yehuda, by the Dead Sea)
      lies at about -1,240 ft; -1,500 ft refuses a sign slip or a metre/foot mix-up only.
    reference: design value, as fly_command.cc had it
    value: -1500.0
    unit: ft

  - id: site_elevation_max
    kind: constant
    doc: Highest threshold elevation b720 fly --site and b720 replay --site accept.
    source: {document: "b720 fly", text: "--site LAT_DEG,LON_DEG,ELEVATION_FT,TRUE_HEADING_DEG"}
    provenance: estimated
    basis: >-
      A sanity bound: the highest airports (Daocheng Yading) lie near 14,500 ft; 15,000 ft
      refuses a typo only.
    reference: design value, as fly_command.cc had it
    value: 15000.0
    unit: ft

  - id: replay_record_max
    kind: constant
    doc: >-
      Largest record (CSV) b720 replay reads: past it the record is refused after reading one
      byte beyond the bound, never held whole (a FIFO or /dev/zero cannot exhaust memory).
    source: {document: "b720 replay", text: "RECORD.csv"}
    provenance: estimated
    basis: >-
      The largest CSV b720 run writes without being asked (csv_output_max, 1000 MB), so every
      record a run or a fly session of the same length writes is replayed; the rows are held as
      doubles (about 0.8 of the text), within a workstation's memory.
    reference: tables/common/run_limits.yaml csv_output_max
    value: 1000
    unit: MB

  - id: replay_line_max
    kind: constant
    doc: >-
      Longest line (the header or a row) of a record b720 replay reads; a longer one is refused
      with its line number before more is read.
    source: {document: "b720 replay", text: "RECORD.csv"}
    provenance: estimated
    basis: >-
      A b720 row is about 100 columns of at most 24 characters (shortest round-trip doubles and
      commas): under 2,600 bytes; the header is 1,500. 64 KiB is twenty-five times that, so only
      a file that is not a record (binary, /dev/zero, one endless line) reaches it.
    reference: CsvHeader and CsvRowFormatter (runtime/output/src/csv_row.cc)
    value: 65536
    unit: byte
