"""Benchmark: the JSBSim co-simulation of Case 3 (60 s) against JSBSim alone for the same simulated time.

    python bench/bench_jsbsim.py [--scenario PATH] [--repeat N]

Co-simulation: the simulation loop of `safewing run` (the scenario's sensors and navigation filter, guidance,
bridge, JSBSim at the scenario's FDM rate, logging), wall time of the loop only. JSBSim alone: the same
trimmed FDM stepped with fixed controls (`FGFDMExec.run()` only, inner-loop and sensor systems included, since
they are part of the model).
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

from safewing.build import build_links, build_run
from safewing.scenario import deep_merge, load_scenario_dict, validate_scenario
from safewing.sim import simulate

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default=str(ROOT / "scenarios/jsbsim/case3_light.yaml"))
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--rate-hz", type=float, help="override guidance.rate_hz (the scenarios use 50 Hz)")
    args = ap.parse_args()
    data = load_scenario_dict(args.scenario)
    if args.rate_hz:
        data = deep_merge(data, {"guidance": {"rate_hz": args.rate_hz}})
    sc = validate_scenario(data, args.scenario)
    cosim, alone, cosim_cpu, alone_cpu, status = [], [], [], [], ""
    for _ in range(args.repeat):
        plant, g, _, _ = build_run(sc)
        reads, actuator = build_links(sc, plant, g)  # the scenario's sensors and navigation filter, as `run` does
        c0 = time.process_time()
        res = simulate(plant, g, sc.duration_s, sc.guidance.cbf.c2, reads, actuator)
        cosim_cpu.append(time.process_time() - c0)
        cosim.append(res.wall_time_s)
        sim_time, status = float(res.column("t")[-1]), res.status.value
        # JSBSim alone: a fresh trimmed FDM of the same scenario, fixed controls, same simulated time
        plant2, _, _, _ = build_run(sc)
        fdm = plant2.core.fdm
        n = int(round(sim_time * sc.plant.fdm_rate_hz))
        run = fdm.run
        t0, c0 = time.perf_counter(), time.process_time()
        for _ in range(n):
            run()
        alone.append(time.perf_counter() - t0)
        alone_cpu.append(time.process_time() - c0)
    c, a = statistics.median(cosim), statistics.median(alone)
    print(f"scenario: {sc.name}  controller: {sc.guidance.controller}  sensors: {sc.sensors.grade}")
    print(f"status: {status}  simulated: {sim_time:.1f} s  FDM rate: {sc.plant.fdm_rate_hz:g} Hz"
          f"  guidance rate: {sc.guidance.rate_hz:g} Hz")
    print(f"co-simulation loop: median {c:.3f} s over {args.repeat} runs = {sim_time / c:.0f}x real time")
    print(f"JSBSim alone (fixed controls): median {a:.3f} s = {sim_time / a:.0f}x real time")
    print(f"ratio co-simulation / JSBSim alone: {c / a:.2f}")
    # CPU time of this process: less sensitive than wall time to other work on a shared machine
    cc, ac = statistics.median(cosim_cpu), statistics.median(alone_cpu)
    print(f"ratio on process CPU time: {cc / ac:.2f} (co-simulation {cc:.3f} s, JSBSim alone {ac:.3f} s)")


if __name__ == "__main__":
    main()
