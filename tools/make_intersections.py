"""Generate a set of random signalized intersections (a network set, `scenario.networks`) with netgenerate.

Each member is one signalized junction at the centre of a netgenerate spider network (one circle, so each
arm is an approach and an exit; the ring between the arms' far ends carries no demand), drawn from the seed:

- arms 3, 4 or 5 (weights 1 : 2 : 1), approach length U(150, 450) m, 1 or 2 lanes, speed limit 30, 40, 50 or
  60 km/h;
- the signal: fixed-time (three in four) or actuated, its green U(20, 40) s rounded, yellow 3 s, netgenerate's
  phase layout `opposites` or `incoming`;
- the platoon enters on arm 0 and leaves by the arm most nearly opposite; every approach carries background
  traffic to each other arm, U(50, 200) veh/h per movement (seeded Poisson arrivals, as `scenario.background`).

    python -m tools.make_intersections --count 20 --seed 0 --out configs/intersections

writes NN.net.xml and NN.yaml (the member: network, origin, destination, background, speed_limit). The same
seed and SUMO version give the same files (netgenerate is deterministic; its header comment, which holds
the command, is the only text that names the output path).
"""

from __future__ import annotations

import argparse
import subprocess
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

SPEEDS_KMH = (30, 40, 50, 60)


@dataclass(frozen=True)
class Intersection:
    arms: int
    length: float
    lanes: int
    speed: float  # m/s
    tls_type: str
    green: int
    layout: str
    demand: tuple[float, ...]  # veh/h per movement, approach-major, to every other arm

    @property
    def exit_arm(self) -> int:
        return self.arms // 2  # arm 0's most nearly opposite arm


def draw(rng: np.random.Generator) -> Intersection:
    """One intersection's parameters, always the same number of draws in the same order."""
    arms = int(rng.choice([3, 4, 4, 5]))
    length = round(float(rng.uniform(150, 450)), 1)
    lanes = int(rng.integers(1, 3))
    speed = round(float(rng.choice(SPEEDS_KMH)) / 3.6, 2)
    tls_type = "actuated" if rng.random() < 0.25 else "static"
    green = int(round(rng.uniform(20, 40)))
    layout = str(rng.choice(["opposites", "incoming"]))
    demand = tuple(round(float(v), 1) for v in rng.uniform(50, 200, size=5 * 4))[: arms * (arms - 1)]
    return Intersection(arms, length, lanes, speed, tls_type, green, layout, demand)


def netgenerate_command(spec: Intersection, net: Path) -> list[str]:
    import sumo

    return [str(Path(sumo.SUMO_HOME) / "bin" / "netgenerate"), "--spider", "--spider.arm-number", str(spec.arms),
            "--spider.circle-number", "1", "--spider.space-radius", repr(spec.length),
            "--default.lanenumber", str(spec.lanes), "--default.speed", repr(spec.speed),
            "--tls.set", "A1", "--tls.default-type", spec.tls_type, "--tls.green.time", str(spec.green),
            "--tls.yellow.time", "3", "--tls.layout", spec.layout, "--no-turnarounds", "true",
            "--output-file", net.name]


def member(spec: Intersection, net: Path) -> dict:
    """The member file's keys: arm k's approach is B{k+1}A1, its exit A1B{k+1}."""
    others = [(a, b) for a in range(spec.arms) for b in range(spec.arms) if a != b]
    background = [{"origin": f"B{a + 1}A1", "destination": f"A1B{b + 1}", "veh_per_hour": rate}
                  for (a, b), rate in zip(others, spec.demand, strict=True)]
    return {"network": net.name, "origin": "B1A1", "destination": f"A1B{spec.exit_arm + 1}",
            "speed_limit": spec.speed, "background": background}


def generate(count: int, seed: int, out: Path) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(seed)
    written = []
    for i in range(count):
        spec = draw(rng)
        net = out / f"{i:02d}.net.xml"
        subprocess.run(netgenerate_command(spec, net), cwd=out, check=True, capture_output=True)
        header = (f"# Intersection {i:02d} of `python -m tools.make_intersections --count {count} --seed {seed}`: "
                  f"{spec.arms} arms of {spec.length:g} m, {spec.lanes} lane(s), {spec.speed * 3.6:.0f} km/h, "
                  f"{spec.tls_type} signal (green {spec.green} s, layout {spec.layout}).\n")
        path = out / f"{i:02d}.yaml"
        path.write_text(header + yaml.safe_dump(member(spec, net), sort_keys=False))
        written += [net, path]
    return written


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m tools.make_intersections", description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=20)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=Path("configs/intersections"))
    args = parser.parse_args(argv)
    for path in generate(args.count, args.seed, args.out):
        print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
