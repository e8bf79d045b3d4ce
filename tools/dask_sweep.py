#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Fly a campaign file's runs (a Monte Carlo set or a sweep) through the Python module on a
dask.distributed cluster; write the runs.csv `b720 campaign` writes, byte for byte.

    /usr/bin/python3 tools/dask_sweep.py scenarios/campaigns/crosswind_sweep.yaml -o runs.csv --local 2
    /usr/bin/python3 tools/dask_sweep.py CAMPAIGN.yaml -o runs.csv --scheduler tcp://host:8786

Each task flies a chunk of run indices with b720.campaign_rows (the campaign executor's own run,
draws and row), so run i is the same run wherever it flies; the rows are put back in run order.
Debian python3-distributed; the workers must import b720 (tools/link_python.sh, the .deb, or
PYTHONPATH).
"""
import argparse
import os
import sys


def fly_chunk(campaign, runs):
    import b720
    return b720.campaign_rows(campaign, runs)


def sweep(client, campaign, chunk):
    import b720
    campaign = os.path.abspath(campaign)
    header = b720.campaign_header(campaign)
    total = b720.campaign_info(campaign)["runs"]
    chunks = [list(range(i, min(i + chunk, total))) for i in range(0, total, chunk)]
    futures = client.map(fly_chunk, [campaign] * len(chunks), chunks, pure=False)
    return header + "".join(client.gather(futures))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("campaign")
    ap.add_argument("-o", "--output", required=True, help="runs.csv to write")
    where = ap.add_mutually_exclusive_group()
    where.add_argument("--scheduler", help="a dask scheduler's address (tcp://host:8786)")
    where.add_argument("--local", type=int, default=2, help="a LocalCluster of N single-threaded worker processes (default 2)")
    ap.add_argument("--chunk", type=int, default=25, help="runs per task (default 25)")
    a = ap.parse_args(argv)
    from dask.distributed import Client, LocalCluster
    if a.scheduler:
        client = Client(a.scheduler)
    else:
        client = Client(LocalCluster(n_workers=a.local, threads_per_worker=1, processes=True, dashboard_address=None))
    try:
        text = sweep(client, a.campaign, a.chunk)
    finally:
        client.close()
    with open(a.output, "w", newline="") as f:
        f.write(text)
    print("dask_sweep: %d runs -> %s" % (text.count("\n") - 1, a.output))
    return 0


if __name__ == "__main__":
    sys.exit(main())
