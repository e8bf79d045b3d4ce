"""b720 replay's record checked before a frame is shown (issue 26, part 3).

A record is what b720 run -o and b720 fly -o write. Each hostile record below was once read past
its rows (a repeated column), played forever (a first t_s of nan, inf or empty), sent NaN
positions to FlightGear with exit 0 (h_ft = -inf), took a row's extra fields silently, or read
/dev/zero until memory ran out; each is now refused with exit 2 and one gcc-style line naming the
file, the line, the byte column and the field.
"""
import os
import subprocess
import time

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
B720 = os.environ.get("B720_BIN", os.path.join(HERE, "..", "..", "build", "b720"))
SHORT = "name: short\ninitial:\n  trim: {altitude_ft: 1500, keas: 160}\nsimulation: {duration_s: 1, output_rate_hz: 10}\n"


@pytest.fixture(scope="module")
def record(tmp_path_factory):
    """A real record: its header and rows as text."""
    d = tmp_path_factory.mktemp("record")
    (d / "s.yaml").write_text(SHORT)
    r = subprocess.run([B720, "run", "s.yaml", "-o", "r.csv"], cwd=d, capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    lines = (d / "r.csv").read_text().splitlines()
    return lines[0].split(","), [l.split(",") for l in lines[1:]]


def write(tmp_path, header, rows, raw=None):
    p = tmp_path / "bad.csv"
    if raw is not None:
        p.write_bytes(raw)
    else:
        p.write_text("\n".join([",".join(header)] + [",".join(r) for r in rows]) + "\n")
    return p


def replay(path, *args):
    return subprocess.run([B720, "replay", os.path.basename(path), "--time-scale", "100", *args], cwd=os.path.dirname(path),
                          capture_output=True, text=True, errors="replace", timeout=30)


def refused(tmp_path, header, rows, raw=None):
    r = replay(write(tmp_path, header, rows, raw))
    assert r.returncode == 2, (r.returncode, r.stdout, r.stderr[-500:])
    assert r.stdout == "", "nothing is replayed from a refused record"
    return r.stderr.splitlines()[0]


def col(fields, k):
    """The byte column (from 1) field k starts at."""
    return sum(len(f) + 1 for f in fields[:k]) + 1


def test_a_good_record_replays(tmp_path, record):
    header, rows = record
    r = replay(write(tmp_path, header, rows))
    assert r.returncode == 0, r.stderr
    assert "replayed" in r.stdout


def test_a_repeated_column_is_refused(tmp_path, record):
    # Read past each row: the header's 100 names made 99 columns, each row read one field short.
    header, rows = record
    h = header + ["h_ft"]
    assert refused(tmp_path, h, [r + ["0"] for r in rows]) == (
        f"bad.csv:1:{col(h, len(header))}: error: column 'h_ft' is repeated (field {len(h)}, first field 4)")


def test_two_hundred_thousand_repeats_are_refused(tmp_path, record):
    # Segfaulted: the header alone is past the longest line a record has.
    header, rows = record
    h = header + ["h_ft"] * 200000
    assert refused(tmp_path, h, rows[:1]) == (
        "bad.csv:1:1: error: line is longer than 65536 bytes (tables/common/input_limits.yaml replay_line_max): not a b720 record")


@pytest.mark.parametrize("name", ["t_s", "h_ft", "psi_deg"])
def test_a_missing_state_column_is_refused(tmp_path, record, name):
    header, rows = record
    k = header.index(name)
    h = header[:k] + header[k + 1:]
    assert refused(tmp_path, h, [r[:k] + r[k + 1:] for r in rows]) == f"bad.csv:1:1: error: not a b720 record: no column '{name}'"


def test_an_unknown_column_is_refused(tmp_path, record):
    # A record b720 writes has a known set of columns (CsvHeader): another is a typo or another tool's.
    header, rows = record
    h = header + ["h_fts"]
    assert refused(tmp_path, h, [r + ["0"] for r in rows]) == (
        f"bad.csv:1:{col(h, len(header))}: error: not a b720 record: unknown column 'h_fts' (field {len(h)}); "
        "a record has the columns b720 run -o writes")


@pytest.mark.parametrize("value", ["nan", "inf", "-inf", ""])
def test_a_first_time_that_is_not_a_number_is_refused(tmp_path, record, value):
    # Never ended: the frames' time never passed a NaN end.
    header, rows = record
    rows = [list(r) for r in rows]
    rows[0][0] = value
    want = "bad.csv:2:1: error: t_s" + (" is empty: a record's position, speed, attitude and time hold a number in every row"
                                         if value == "" else f": '{value}' is not a finite number")
    assert refused(tmp_path, header, rows) == want


def test_an_infinite_height_is_refused_before_flightgear_sees_it(tmp_path, record):
    # Sent NaN positions to FlightGear and exited 0.
    header, rows = record
    rows = [list(r) for r in rows]
    k = header.index("h_ft")
    rows[3][k] = "-inf"
    assert refused(tmp_path, header, rows) == f"bad.csv:5:{col(rows[3], k)}: error: h_ft: '-inf' is not a finite number"


def test_a_non_finite_value_in_any_column_is_refused(tmp_path, record):
    header, rows = record
    rows = [list(r) for r in rows]
    k = header.index("gear_nose_lbf")
    rows[1][k] = "1e999"  # past the largest double
    assert refused(tmp_path, header, rows) == f"bad.csv:3:{col(rows[1], k)}: error: gear_nose_lbf: '1e999' is not a finite number"


def test_text_where_a_number_belongs_is_refused(tmp_path, record):
    header, rows = record
    rows = [list(r) for r in rows]
    rows[2][4] = "fast"
    assert refused(tmp_path, header, rows) == f"bad.csv:4:{col(rows[2], 4)}: error: V_fps: 'fast' is not a finite number"


def test_time_that_does_not_increase_is_refused(tmp_path, record):
    header, rows = record
    rows = [list(r) for r in rows]
    rows[4][0] = rows[3][0]
    assert refused(tmp_path, header, rows) == f"bad.csv:6:1: error: t_s = {rows[3][0]} does not increase (the row before has {rows[3][0]})"


def test_a_row_with_extra_fields_is_refused(tmp_path, record):
    # The fields past the header's were ignored.
    header, rows = record
    rows = [list(r) for r in rows]
    rows[2] = rows[2] + ["7", "8"]
    assert refused(tmp_path, header, rows) == (
        f"bad.csv:4:{col(rows[2], len(header))}: error: {len(header) + 2} fields, the header has {len(header)}")


def test_a_row_with_too_few_fields_is_refused(tmp_path, record):
    header, rows = record
    rows = [list(r) for r in rows]
    rows[2] = rows[2][:10]
    line = ",".join(rows[2])
    assert refused(tmp_path, header, rows) == f"bad.csv:4:{len(line) + 1}: error: 10 fields, the header has {len(header)}"


def test_a_header_alone_is_refused(tmp_path, record):
    header, _ = record
    assert refused(tmp_path, header, []) == "bad.csv:2:1: error: no rows after the header"


def test_an_empty_file_is_refused(tmp_path):
    assert refused(tmp_path, None, None, raw=b"") == "bad.csv:1:1: error: empty: not a b720 record (no header)"


def test_dev_zero_is_refused_without_reading_it_all(tmp_path):
    # Read until memory ran out.
    start = time.monotonic()
    r = subprocess.run([B720, "replay", "/dev/zero"], capture_output=True, text=True, timeout=30)
    assert r.returncode == 2
    assert r.stderr.splitlines()[0] == (
        "/dev/zero:1:1: error: line is longer than 65536 bytes (tables/common/input_limits.yaml replay_line_max): not a b720 record")
    assert time.monotonic() - start < 10


def test_replay_scenario_is_bounded(tmp_path, record):
    header, rows = record
    r = replay(write(tmp_path, header, rows), "--scenario", "/dev/zero")
    assert r.returncode == 2 and r.stderr.splitlines()[0] == "/dev/zero:1:1: error: scenario is larger than 4 MiB"


def test_replay_takes_a_site(tmp_path, record):
    header, rows = record
    r = replay(write(tmp_path, header, rows), "--site", "39.4576,-74.5772,75,127.6")
    assert r.returncode == 0 and "replayed" in r.stdout, r.stderr
    r = replay(write(tmp_path, header, rows), "--site", "39.4576,-74.5772,75,360")
    assert r.returncode == 2 and r.stderr.splitlines()[0] == (
        "b720: error: --site: latitude within +-90, longitude within +-180, elevation -1500 .. 15000 ft "
        "(tables/common/input_limits.yaml), heading 0 .. 360 deg")
