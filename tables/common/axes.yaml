concern: axes
doc: >-
  Breakpoint sets shared by several tables. The runtime locates each once per
  derivative evaluation (prelookup) and passes the Index to every table on it.
entries:
  - id: mach_table11
    kind: axis
    doc: Mach number breakpoints of Tables 11 and 12.
    source: {document: b720b-model-report, table: "11, 12"}
    provenance: report
    name: mach
    unit: "1"
    breakpoints: [0.0, 0.2, 0.4]

  - id: altitude_table11
    kind: axis
    doc: Altitude breakpoints of Tables 11, 12 and 15 (sea level, 10,000 ft, 20,000 ft).
    source: {document: b720b-model-report, table: "11, 12, 15"}
    provenance: report
    name: h
    unit: ft
    breakpoints: [0.0, 10000.0, 20000.0]

  - id: flap_three
    kind: axis
    doc: Trailing-edge flap angles of Table 10 (flaps up, 30, 50 deg); reused by estimates drawn for the same settings.
    source: {document: b720b-model-report, table: 10}
    provenance: report
    name: flap
    unit: deg
    breakpoints: [0.0, 30.0, 50.0]

  - id: cl_lateral
    kind: axis
    doc: >-
      Lift-coefficient breakpoints chosen for the lateral-directional charts (Figures 17, 22-29),
      spanning cruise (CL about 0.7) to the flaps-50 approach (CL about 1.2) and beyond.
    source: {document: b720b-model-report, figure: "17, 22-29"}
    provenance: estimated
    basis: Breakpoints placed every 0.4 in CL over the range the model flies (0 to 1.6); the charts themselves are lost.
    reference: b720b-model-report Tables 7-9 (variables required for programming)
    name: c_l
    unit: "1"
    breakpoints: [0.0, 0.4, 0.8, 1.2, 1.6]
