"""Outputs that cannot be hijacked or lost, through the real b720 binary (issue 15, part 1-2).

Each case works in its own temporary directory and checks the exit status, the exact message,
and that no file other than the intended outputs was created, changed or replaced.
"""
import os
import signal
import stat
import subprocess
import threading
import time

B720 = os.environ.get("B720_BIN", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build", "b720"))

SHORT = "name: short\ninitial: {trim: {altitude_ft: 5000, keas: 200}}\nsimulation: {duration_s: 2, output_rate_hz: 10}\n"
LONG = "name: long\ninitial: {trim: {altitude_ft: 5000, keas: 200}}\nsimulation: {duration_s: 7200, rate_hz: 1000, output_rate_hz: 1000}\n"


def run(tmp_path, *args, text=SHORT, timeout=60):
    (tmp_path / "s.yaml").write_text(text)
    return subprocess.run([B720, "run", "s.yaml", *args], cwd=tmp_path, capture_output=True, text=True, timeout=timeout)


def listing(tmp_path):
    return sorted(os.listdir(tmp_path))


def error_line(r):
    return next(l for l in r.stderr.splitlines() if "error" in l)


def test_outputs_naming_the_same_file_are_refused_before_the_run(tmp_path):
    r = run(tmp_path, "-o", "out.csv", "--summary", "out.csv")
    assert r.returncode == 2
    assert error_line(r) == "b720 run: error: -o and --summary name the same file ('out.csv'); nothing was written"
    assert listing(tmp_path) == ["s.yaml"]


def test_output_naming_the_scenario_is_refused_and_the_scenario_kept(tmp_path):
    r = run(tmp_path, "--summary", "./s.yaml")
    assert r.returncode == 2
    assert error_line(r) == "b720 run: error: --summary './s.yaml' is the input 's.yaml': it would be overwritten; nothing was written"
    assert (tmp_path / "s.yaml").read_text() == SHORT


def test_two_outputs_on_standard_output_are_refused(tmp_path):
    r = run(tmp_path, "-o", "-", "--summary", "-")
    assert r.returncode == 2
    assert error_line(r) == "b720 run: error: two outputs on standard output ('-'); nothing was written"


def test_a_missing_directory_is_found_before_the_run(tmp_path):
    (tmp_path / "old.csv").write_text("old\n")
    r = run(tmp_path, "-o", "old.csv", "--summary", "nodir/sum.json")
    assert r.returncode == 2
    assert error_line(r) == "b720 run: error: cannot write 'nodir/sum.json': its directory nodir does not exist; nothing was written"
    assert (tmp_path / "old.csv").read_text() == "old\n"  # not replaced by a run that then fails
    assert listing(tmp_path) == ["old.csv", "s.yaml"]


def test_csv_streams_to_standard_output(tmp_path):
    r = run(tmp_path, "-o", "-")
    assert r.returncode == 0
    lines = r.stdout.splitlines()
    assert lines[0].startswith("t_s,north_ft,east_ft,h_ft,")
    assert sum(1 for l in lines if l[:1].isdigit()) == 21  # 2 s at 10 rows a second, and t = 0
    assert listing(tmp_path) == ["s.yaml"]


def test_a_device_is_written_in_place_never_replaced(tmp_path):
    before = os.stat("/dev/null")
    r = run(tmp_path, "-o", "/dev/null")
    assert r.returncode == 0
    after = os.stat("/dev/null")
    assert stat.S_ISCHR(after.st_mode) and (after.st_ino, after.st_rdev) == (before.st_ino, before.st_rdev)


def test_a_fifo_is_written_in_place(tmp_path):
    fifo = tmp_path / "pipe.csv"
    os.mkfifo(fifo)
    got = []
    reader = threading.Thread(target=lambda: got.append(open(fifo, "rb").read()))
    reader.start()
    r = run(tmp_path, "-o", "pipe.csv")
    reader.join(timeout=30)
    assert r.returncode == 0
    assert got and got[0].startswith(b"t_s,")
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)


def test_a_replaced_file_keeps_its_mode_and_a_symlink_stays_a_link(tmp_path):
    (tmp_path / "out.csv").write_text("old\n")
    os.chmod(tmp_path / "out.csv", 0o640)
    (tmp_path / "target.json").write_text("{}\n")
    os.symlink("target.json", tmp_path / "link.json")
    r = run(tmp_path, "-o", "out.csv", "--summary", "link.json")
    assert r.returncode == 0, r.stderr
    assert stat.S_IMODE(os.stat(tmp_path / "out.csv").st_mode) == 0o640
    assert (tmp_path / "out.csv").read_text().startswith("t_s,")
    assert os.path.islink(tmp_path / "link.json")
    assert '"status"' in (tmp_path / "target.json").read_text()
    assert listing(tmp_path) == ["link.json", "out.csv", "s.yaml", "target.json"]


def start_long(tmp_path, preexec=None):
    (tmp_path / "s.yaml").write_text(LONG)
    # LONG's CSV would be about 8 GB: the limit is raised, the run is stopped long before.
    return subprocess.Popen([B720, "run", "s.yaml", "-o", "out.csv", "--summary", "sum.json", "--max-output-mb", "10000"], cwd=tmp_path,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, preexec_fn=preexec)


def wait_for_start(tmp_path, p):
    # The temporary outputs exist once the run has begun flying.
    for _ in range(200):
        if any(n.startswith(".out.csv.b720-") for n in os.listdir(tmp_path)) or p.poll() is not None:
            return
        time.sleep(0.02)


def test_sighup_ends_the_run_with_complete_outputs_and_no_temporary_file(tmp_path):
    p = start_long(tmp_path)
    wait_for_start(tmp_path, p)
    time.sleep(0.3)
    p.send_signal(signal.SIGHUP)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130, err
    assert listing(tmp_path) == ["out.csv", "s.yaml", "sum.json"]
    assert '"interrupted":true' in (tmp_path / "sum.json").read_text().replace(" ", "")
    assert (tmp_path / "out.csv").read_text().endswith("\n")


def test_an_ignored_sigint_stays_ignored(tmp_path):
    p = start_long(tmp_path, preexec=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN))
    wait_for_start(tmp_path, p)
    p.send_signal(signal.SIGINT)
    time.sleep(0.5)
    assert p.poll() is None, "a SIGINT the caller ignores must not stop the run"
    p.send_signal(signal.SIGTERM)
    p.communicate(timeout=60)
    assert p.returncode == 130
    assert listing(tmp_path) == ["out.csv", "s.yaml", "sum.json"]
