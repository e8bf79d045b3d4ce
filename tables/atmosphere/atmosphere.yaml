concern: atmosphere
doc: >-
  US Standard Atmosphere 1976 (NOAA-S/T 76-1562) in English units, troposphere and lower
  stratosphere to 65,617 ft geopotential, with a temperature offset. The report asks for 'any
  standard atmospheric table such as that given in Reference 6'; the defining constants are data
  here and the layer equations are formulas.
entries:
  - id: sea_level_temperature
    kind: constant
    doc: US 1976 sea-level temperature T0.
    source: {document: b720b-model-report, section: GENERAL DISCUSSION, text: available from any standard atmospheric table such as that given in Reference 6}
    provenance: report
    basis: 288.15 K x 1.8.
    value: 518.67
    unit: degR

  - id: sea_level_pressure
    kind: constant
    doc: US 1976 sea-level pressure p0.
    source: {document: b720b-model-report, section: GENERAL DISCUSSION, text: standard atmospheric table (Reference 6)}
    provenance: report
    basis: "101,325 Pa / 47.88026."
    value: 2116.217
    unit: psf

  - id: sea_level_density
    kind: constant
    doc: US 1976 sea-level density rho0 (for equivalent airspeed).
    source: {document: b720b-model-report, section: GENERAL DISCUSSION, text: v_e = sqrt(rho / rho_h=0) v}
    provenance: report
    basis: public-facts.md section 6 table.
    value: 0.002376891
    unit: slugpft3

  - id: lapse_rate
    kind: constant
    doc: Tropospheric temperature lapse rate (6.5 K per geopotential km).
    source: {document: b720b-model-report, section: GENERAL DISCUSSION, text: standard atmospheric table (Reference 6)}
    provenance: report
    basis: 6.5 K/km x 1.8 x 0.3048 / 1000 = 0.0035662 degR/ft.
    value: 0.00356616
    unit: degR/ft

  - id: gas_constant
    kind: constant
    doc: "Specific gas constant of air R = R*/M0."
    source: {document: b720b-model-report, section: GENERAL DISCUSSION, text: standard atmospheric table (Reference 6)}
    provenance: report
    basis: 8314.32/28.9644 = 287.053 J/(kg K) = 1716.56 ft^2/(s^2 degR).
    value: 1716.557
    unit: "ft2/(s2*degR)"

  - id: standard_gravity
    kind: constant
    doc: Standard gravity g0 of the geopotential altitude definition.
    source: {document: b720b-model-report, section: GENERAL DISCUSSION, text: standard atmospheric table (Reference 6)}
    provenance: report
    basis: 9.80665 m/s^2 / 0.3048.
    value: 32.17405
    unit: fps2

  - id: heat_capacity_ratio
    kind: constant
    doc: Ratio of specific heats gamma.
    source: {document: b720b-model-report, section: GENERAL DISCUSSION, text: standard atmospheric table (Reference 6)}
    provenance: report
    value: 1.4
    unit: "1"

  - id: tropopause_altitude
    kind: constant
    doc: Geopotential altitude of the tropopause (11 km).
    source: {document: b720b-model-report, section: GENERAL DISCUSSION, text: standard atmospheric table (Reference 6)}
    provenance: report
    value: 36089.24
    unit: ft

  - id: tropopause_temperature
    kind: constant
    doc: "Standard temperature from the tropopause to 65,617 ft (216.65 K)."
    source: {document: b720b-model-report, section: GENERAL DISCUSSION, text: standard atmospheric table (Reference 6)}
    provenance: report
    value: 389.97
    unit: degR

  - id: tropopause_pressure
    kind: constant
    doc: "Standard pressure at the tropopause (22,632.06 Pa)."
    source: {document: b720b-model-report, section: GENERAL DISCUSSION, text: standard atmospheric table (Reference 6)}
    provenance: report
    value: 472.6799
    unit: psf

  - id: atmosphere_temperature
    kind: formula
    doc: >-
      Ambient temperature at geopotential altitude h with a temperature offset dT from standard.
    source: {document: b720b-model-report, section: GENERAL DISCUSSION, text: programmed as a function of altitude and temperature}
    provenance: report
    output: {name: temperature, unit: degR}
    inputs:
      - {name: h, unit: ft, range: [-2000.0, 65617.0]}
      - {name: delta_t, unit: degR, range: [-90.0, 90.0]}
    piecewise:
      on: h
      extrapolation: clamp
      branches:
        - {from: -2000.0, to: 36089.24, expr: "sea_level_temperature - lapse_rate * h + delta_t"}
        - {from: 36089.24, to: 65617.0, expr: "tropopause_temperature + delta_t"}

  - id: atmosphere_pressure
    kind: formula
    doc: >-
      Ambient pressure at geopotential altitude h (a temperature offset leaves pressure at a given
      pressure altitude unchanged).
    source: {document: b720b-model-report, section: GENERAL DISCUSSION, text: standard atmospheric table (Reference 6)}
    provenance: report
    output: {name: pressure, unit: psf}
    inputs:
      - {name: h, unit: ft, range: [-2000.0, 65617.0]}
    piecewise:
      on: h
      extrapolation: clamp
      branches:
        - from: -2000.0
          to: 36089.24
          expr: "sea_level_pressure * (1.0 - lapse_rate * h / sea_level_temperature) ** (standard_gravity / (gas_constant * lapse_rate))"
          polynomial:
            degree: 12
            max_relative_error: 1.0e-15
            basis: >-
              Estimated, an addition beyond the report (issue 27): the runtime evaluates the
              troposphere's power law as the generator's degree-12 polynomial in h interpolating it
              at Chebyshev points of the layer (13 multiply-adds instead of std::pow's ~125
              instructions, at every new altitude of an RK4 stage). The generator holds both the
              fit (its double coefficients evaluated exactly: 1.8e-16 at most, relative) and the
              emitted code's own double arithmetic (t's and Horner's roundings: 4.2e-16 on its
              grid) to this bound, 1e-15 (about 5-9 ulp). Measured over -2,000 to 36,089 ft on a
              0.37 ft grid and 200,000 random points (tables_test Atmosphere*): 4.04 ulp from the
              exact law at most, where the std::pow form it replaces is 6.82 ulp from it. The expr
              above stays the definition the check points test; the formula clamps h to its range,
              so the fit is never evaluated outside its layer.
        - {from: 36089.24, to: 65617.0, expr: "tropopause_pressure * exp(-standard_gravity * (h - tropopause_altitude) / (gas_constant * tropopause_temperature))"}

  - id: atmosphere_density
    kind: formula
    documentation_only: true
    documentation_only_reason: >-
      The checked reference for density: the runtime computes rho = p / (R T) in
      runtime/atmosphere/src/air_data.cc sharing one pressure evaluation; the check points compare
      this formula with interp.py.
    doc: "Air density rho = p / (R T), with the offset temperature."
    source: {document: b720b-model-report, section: GENERAL DISCUSSION, text: atmospheric density rho ... programmed as a function of altitude and temperature}
    provenance: report
    output: {name: density, unit: slugpft3}
    inputs:
      - {name: h, unit: ft, range: [-2000.0, 65617.0]}
      - {name: delta_t, unit: degR, range: [-90.0, 90.0]}
    piecewise:
      on: h
      extrapolation: clamp
      branches:
        - {from: -2000.0, to: 36089.24, expr: "sea_level_pressure * (1.0 - lapse_rate * h / sea_level_temperature) ** (standard_gravity / (gas_constant * lapse_rate)) / (gas_constant * (sea_level_temperature - lapse_rate * h + delta_t))"}
        - {from: 36089.24, to: 65617.0, expr: "tropopause_pressure * exp(-standard_gravity * (h - tropopause_altitude) / (gas_constant * tropopause_temperature)) / (gas_constant * (tropopause_temperature + delta_t))"}

  - id: atmosphere_sound_speed
    kind: formula
    documentation_only: true
    documentation_only_reason: >-
      The checked reference for the speed of sound: runtime/atmosphere/src/air_data.cc computes
      sqrt(gamma R T) from the same constants inline; the check points compare this formula with
      interp.py.
    doc: "Speed of sound sqrt(gamma R T), with the offset temperature."
    source: {document: b720b-model-report, section: GENERAL DISCUSSION, text: speed of sound a ... programmed as a function of altitude and temperature}
    provenance: report
    output: {name: sound_speed, unit: fps}
    inputs:
      - {name: h, unit: ft, range: [-2000.0, 65617.0]}
      - {name: delta_t, unit: degR, range: [-90.0, 90.0]}
    piecewise:
      on: h
      extrapolation: clamp
      branches:
        - {from: -2000.0, to: 36089.24, expr: "sqrt(heat_capacity_ratio * gas_constant * (sea_level_temperature - lapse_rate * h + delta_t))"}
        - {from: 36089.24, to: 65617.0, expr: "sqrt(heat_capacity_ratio * gas_constant * (tropopause_temperature + delta_t))"}
