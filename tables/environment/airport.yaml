concern: airport
doc: >-
  Where on the Earth a run is shown when it is sent to FlightGear (b720 fly): the surveyed
  threshold of runway 13 at Atlantic City International (KACY), beside the FAA William J. Hughes
  Technical Center (the report's NAFEC). The flight itself stays on b720's flat Earth; the
  threshold of the scenario's runway is placed on this one, its heading turned onto this
  runway's (runtime/realtime/src/geodetic.cc, docs/flightgear.md). None of it is in the 720B
  report: each entry is the FAA's published figure as the source names it.
entries:
  - id: kacy_rwy13_latitude
    kind: constant
    doc: Geodetic latitude (WGS-84) of the runway 13 threshold, centreline.
    source: {document: "FAA NASR APT_RWY_END.csv, cycle 2026-10-01", text: "ACY runway end 13, LAT_DECIMAL 39.46426008"}
    provenance: estimated
    basis: >-
      The FAA's surveyed runway-end position (NASR, from the airport's 5010 record), as
      transcribed from the 2026-10-01 NASR CSV in a public repository's KACY source-data notes;
      the FAA's own file was not reachable from here. Cross-check: FlightGear 2020.3.16's
      Airports/apt.dat.gz (Debian flightgear-data-base) puts the 13 end at 39.46426100,
      -74.59101400, 0.25 m from this point (GeographicLib inverse), and NASR records no displaced
      threshold on 13.
    reference: >-
      FAA NASR 28-day subscription 2026-10-01, APT_RWY_END (transcription in a public KACY data
      notes file); FlightGear 2020.3.16 apt.dat.gz runway record for KACY
    value: 39.46426008
    unit: deg
    min: -90.0
    max: 90.0

  - id: kacy_rwy13_longitude
    kind: constant
    doc: Geodetic longitude (WGS-84, east positive) of the runway 13 threshold, centreline.
    source: {document: "FAA NASR APT_RWY_END.csv, cycle 2026-10-01", text: "ACY runway end 13, LONG_DECIMAL -74.5910113"}
    provenance: estimated
    basis: As kacy_rwy13_latitude (same NASR record; FlightGear's apt.dat agrees to 0.25 m).
    reference: FAA NASR 2026-10-01 APT_RWY_END; FlightGear 2020.3.16 apt.dat.gz
    value: -74.5910113
    unit: deg
    min: -180.0
    max: 180.0

  - id: kacy_rwy13_elevation
    kind: constant
    doc: >-
      Elevation of the runway 13 threshold above mean sea level. Sent to FlightGear as the
      threshold's height above the WGS-84 ellipsoid, which FlightGear takes for sea level (it
      models no geoid); its airport data give the field 75 ft.
    source: {document: "FAA NASR APT_RWY_END.csv, cycle 2026-10-01", text: "ACY runway end 13, threshold elevation 74.8 ft, TDZE 74.8 ft"}
    provenance: estimated
    basis: The FAA's surveyed threshold elevation, as kacy_rwy13_latitude.
    reference: FAA NASR 2026-10-01 APT_RWY_END; FlightGear 2020.3.16 apt.dat.gz (airport elevation 75 ft)
    value: 74.8
    unit: ft
    min: -1000.0
    max: 14000.0

  - id: kacy_rwy13_true_heading
    kind: constant
    doc: >-
      True heading of runway 13 (landing direction): the direction of the centreline from the
      13 threshold towards the 31 threshold, at the 13 threshold.
    source: {document: "FAA NASR APT_RWY_END.csv, cycle 2026-10-01", text: "ACY runway end 13, TRUE_ALIGNMENT 118; runway end 31 at 39.45137069, -74.55973902"}
    provenance: estimated
    basis: >-
      NASR gives the true alignment as a whole degree (118); a half degree off would put the far
      end 87 ft from the painted centreline. This is the WGS-84 geodesic azimuth from the 13 to
      the 31 threshold of the same NASR record, 117.989389 deg (GeographicLib 2.0
      Geodesic.WGS84.Inverse, Debian python3-geographiclib), which rounds to the published 118.
    reference: FAA NASR 2026-10-01 APT_RWY_END (both ends); Karney, Algorithms for geodesics, J. Geodesy 87 (2013)
    value: 117.989389
    unit: deg
    min: 0.0
    max: 360.0

  - id: kacy_rwy13_length
    kind: constant
    doc: Length of runway 13/31 between its thresholds.
    source: {document: "FAA NASR APT_RWY.csv, cycle 2026-10-01", text: "ACY runway 13/31, RWY_LEN 10001 ft x 150 ft, asphalt, grooved"}
    provenance: estimated
    basis: >-
      The published length; the geodesic between the two NASR thresholds is 10,000.8 ft
      (GeographicLib), and FlightGear's apt.dat ends are 9,999.4 ft apart.
    reference: FAA NASR 2026-10-01 APT_RWY; FlightGear 2020.3.16 apt.dat.gz
    value: 10001.0
    unit: ft
    min: 1000.0
    max: 20000.0

  - id: kacy_rwy13_width
    kind: constant
    doc: Paved width of runway 13/31.
    source: {document: "FAA NASR APT_RWY.csv, cycle 2026-10-01", text: "ACY runway 13/31, RWY_WIDTH 150 ft"}
    provenance: estimated
    basis: The published width (FlightGear's apt.dat gives 46.02 m, 151 ft).
    reference: FAA NASR 2026-10-01 APT_RWY; FlightGear 2020.3.16 apt.dat.gz
    value: 150.0
    unit: ft
    min: 75.0
    max: 400.0
