"""Runs the jobs of a parameter sweep on both cores, in order, printing progress."""
from multiprocessing import Pool


def parallel_map(function, jobs, processes=2):
    results = []
    with Pool(processes) as pool:
        for k, r in enumerate(pool.imap(function, jobs)):
            results.append(r)
            print(f"\r{k + 1}/{len(jobs)} runs", end="", flush=True)
    print()
    return results
