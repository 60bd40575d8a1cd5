"""``replicate``: one subcommand per pipeline stage (see dvc.yaml), plus ``evaluate`` for users."""

from __future__ import annotations

import argparse
import dataclasses
import hashlib
import json
import sys
from pathlib import Path

import numpy as np

from replicate import paths
from replicate.config import Params, load_params


def _params(args) -> Params:
    params = load_params(args.params)
    set_threads(params.threads)
    return params


def set_threads(n: int) -> None:
    """Use ``n`` threads in torch and in the numba kernels.

    Both share one OpenMP runtime, and a numba parallel kernel resets OpenMP's thread count to
    numba's own, so setting torch's alone does not hold.
    """
    import numba
    import torch  # deferred: `replicate --help` should not pay for it

    numba.set_num_threads(min(n, numba.config.NUMBA_NUM_THREADS))
    torch.set_num_threads(n)


# Left out of a PPO stage's checkpoint fingerprint, so that a raised budget resumes the run.
_BUDGET = ("total_timesteps", "max_timesteps", "checkpoint_every")


def _fingerprint(*parts) -> str:
    return hashlib.sha256(json.dumps(parts, sort_keys=True, default=vars).encode()).hexdigest()


def ppo_stage_fingerprint(params: Params, name: str, speed: float, section) -> str:
    """The checkpoint fingerprint of PPO stage ``name``@``speed``, whose settings are ``section``.

    :param params: the pipeline's params
    :param name: stage name (teacher, student_pretrain)
    :param speed: target speed
    :param section: that stage's params section; its budget fields are left out
    :return: a hex digest
    """
    settings = {k: v for k, v in vars(section).items() if k not in _BUDGET}
    return _fingerprint(name, speed, params.seed, params.control_steps, settings,
                        vars(params.forests))


def dagger_stage_fingerprint(params: Params, speed: float, teacher, student) -> str:
    """The checkpoint fingerprint of dagger@``speed`` from ``teacher`` and pre-trained ``student``.

    :return: a hex digest
    """
    return _fingerprint("dagger", speed, params.seed, params.beta, vars(params.dagger),
                        vars(params.forests), teacher.meta, student.meta)


def _worlds(params: Params, speed: float):
    from replicate.world.config import WorldConfig

    f = params.forests
    common = {"speed": speed, "density": f.density, "control_steps": params.control_steps}
    return WorldConfig(length=f.train_length, **common), WorldConfig(length=f.eval_length, **common)


def _check_speed(speed: float) -> None:
    if speed <= 0:
        raise SystemExit(f"error: --speed must be in (0, inf), got {speed:g}")


def cmd_forests(args) -> None:
    """Stage forests: training, validation and evaluation forests from disjoint seed streams."""
    from replicate.world.forest import Stream, generate_forests

    params = _params(args)
    train, evaluation = _worlds(params, 1.0)
    f = params.forests
    for split, config, n, stream in [("train", train, f.n_train, Stream.TRAIN),
                                     ("validation", evaluation, f.n_validation, Stream.VALIDATION),
                                     ("evaluation", evaluation, f.n_evaluation, Stream.EVALUATION)]:
        generate_forests(config, n, params.seed, stream).save(paths.forests_file(split))
        print(f"{paths.forests_file(split)}: {n} forests of {config.n_cylinders} cylinders")


def _train_ppo_stage(args, name: str, train_fn, section) -> None:
    from replicate.world.forest import Forests

    params = _params(args)
    _check_speed(args.speed)
    forests = Forests.load(paths.require(paths.forests_file("train"), "forests"))
    train_config, _ = _worlds(params, args.speed)
    fingerprint = ppo_stage_fingerprint(params, name, args.speed, section(params))
    policy, curve, record = train_fn(params, train_config, forests,
                                     paths.checkpoint_dir(name, args.speed), fingerprint)
    paths.write_csv(paths.curve_file(name, args.speed), curve)
    paths.write_json(paths.training_record(name, args.speed), record)
    policy.save(paths.model_dir(name, args.speed))
    print(json.dumps(record))


def cmd_teacher(args) -> None:
    """Stage teacher@speed."""
    from replicate.training.teacher import train_teacher

    _train_ppo_stage(args, "teacher", train_teacher, lambda p: p.teacher)


def cmd_student_pretrain(args) -> None:
    """Stage student_pretrain@speed."""
    from replicate.training.student import pretrain_student

    _train_ppo_stage(args, "student_pretrain", pretrain_student, lambda p: p.student_pretrain)


def cmd_dagger(args) -> None:
    """Stage dagger@speed."""
    from replicate.policies import load_policy
    from replicate.training.dagger import run_dagger
    from replicate.world.forest import Forests

    params = _params(args)
    v = args.speed
    _check_speed(v)
    teacher = load_policy(paths.require(paths.model_dir("teacher", v), f"teacher@{v:g}"))
    student = load_policy(paths.require(paths.model_dir("student_pretrain", v),
                                        f"student_pretrain@{v:g}"))
    train = Forests.load(paths.require(paths.forests_file("train"), "forests"))
    validation = Forests.load(paths.require(paths.forests_file("validation"), "forests"))
    train_config, eval_config = _worlds(params, v)
    fingerprint = dagger_stage_fingerprint(params, v, teacher, student)
    best, curve, record = run_dagger(teacher, student, params.dagger, params.beta, train_config,
                                     train, eval_config, validation, params.seed,
                                     paths.checkpoint_dir("dagger", v), fingerprint)
    paths.write_csv(paths.curve_file("dagger", v), curve)
    paths.write_json(paths.training_record("dagger", v), record)
    best.save(paths.model_dir("student", v))
    print(json.dumps(record))


def cmd_evaluate(args) -> None:
    """Evaluate a policy folder in unseen forests; write the metrics JSON (and trajectories)."""
    from replicate.evaluation.evaluate import evaluate_policy
    from replicate.policies import load_policy
    from replicate.world.config import WorldConfig
    from replicate.world.forest import Forests, Stream, generate_forests

    if args.episodes < 1:
        raise SystemExit(f"error: --episodes must be in [1, inf), got {args.episodes}")
    if args.density is not None and args.density <= 0:
        raise SystemExit(f"error: --density must be in (0, inf), got {args.density:g}")
    policy_dir = Path(args.policy)
    if not (policy_dir / "meta.json").exists():
        raise SystemExit(f"error: {policy_dir} is not a policy folder (no meta.json): train it "
                         "first with `dvc repro`, or pass a folder under data/models/")
    policy = load_policy(policy_dir)
    speed = args.speed if args.speed is not None else policy.speed
    set_threads(args.threads)
    if args.forests:
        forests = Forests.load(paths.require(Path(args.forests), "forests"))
        config = WorldConfig(speed=speed, length=forests.length, **policy.interface)
    else:
        config = WorldConfig(speed=speed, length=args.length,
                             density=args.density if args.density is not None else 0.04,
                             **policy.interface)
        n = min(args.episodes, 100)
        forests = generate_forests(config, n, args.seed, Stream.EVALUATION)
    result = evaluate_policy(policy, config, forests, args.episodes, seed=args.seed,
                             keep=args.keep)
    metrics = {"policy": str(policy_dir), "kind": policy.kind, "speed": speed,
               "density": config.density, "seed": args.seed, **result.metrics()}
    paths.write_json(Path(args.out), metrics)
    if args.trajectories:
        out = Path(args.trajectories)
        out.parent.mkdir(parents=True, exist_ok=True)
        tmp = out.with_suffix(".tmp.npz")
        np.savez_compressed(tmp, **result.trajectories)
        tmp.replace(out)
    print(json.dumps({k: metrics[k] for k in ("kind", "speed", "success_rate", "mean_vx",
                                               "max_vx", "failures")}))


def cmd_density(args) -> None:
    """Stage density@speed: teacher and student in fresh forests of each density."""
    from replicate.evaluation.evaluate import evaluate_policy
    from replicate.policies import load_policy
    from replicate.world.config import WorldConfig
    from replicate.world.forest import Stream, generate_forests

    params = _params(args)
    v = args.speed
    _check_speed(v)
    policies = {kind: load_policy(paths.require(paths.model_dir(kind, v), stage))
                for kind, stage in [("teacher", f"teacher@{v:g}"), ("student", f"dagger@{v:g}")]}
    rows = []
    for density in params.density.values:
        config = WorldConfig(speed=v, length=params.forests.eval_length, density=density)
        forests = generate_forests(config, params.density.episodes, params.seed, Stream.EVALUATION)
        for kind, policy in policies.items():
            config = dataclasses.replace(config, **policy.interface)
            m = evaluate_policy(policy, config, forests, params.density.episodes,
                                seed=params.seed, progress=False).metrics()
            rows.append({"kind": kind, "density": density, **m})
            print(f"{kind} density {density:g}: success {m['success_rate']:.3f}")
    paths.write_json(paths.density_file(v), {"speed": v, "results": rows})


def cmd_table2(args) -> None:
    """Stage table2: reports/table2.md and .csv."""
    from replicate.evaluation.table2 import table_rows, to_csv, to_markdown

    params = _params(args)
    rows = table_rows(params.speeds)
    if not any(r["evaluated"] for r in rows):
        paths.require(paths.eval_file("teacher", params.speeds[0]), f"evaluate@{params.speeds[0]:g}")
    header = ("# Table II: state-based teacher and vision-based student, 5-drone swarms, "
              f"{params.evaluate.episodes} unseen {params.forests.eval_length:g} m forests\n\n")
    paths.write_text(paths.REPORTS / "table2.md", header + to_markdown(rows))
    paths.write_text(paths.REPORTS / "table2.csv", to_csv(rows))
    print(to_markdown(rows))


def cmd_figures(args) -> None:
    """Stage figures: execute every notebook in notebooks/ headless."""
    import os
    import subprocess

    env = {**os.environ, "MPLBACKEND": "Agg"}
    notebooks = sorted(Path("notebooks").glob("*.py"))
    for nb in notebooks:
        print(f"running {nb}")
        subprocess.run([sys.executable, str(nb)], check=True, env=env)


def cmd_smoke(args) -> None:
    """Run the whole dvc.yaml on params-tiny.yaml in a copy of the repository."""
    from replicate.smoke import main as smoke

    smoke(args.keep)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="replicate", description=__doc__)
    parser.add_argument("--params", default="params.yaml", help="parameter file")
    sub = parser.add_subparsers(dest="command", required=True)

    sub.add_parser("forests", help=cmd_forests.__doc__).set_defaults(fn=cmd_forests)
    for name, fn in [("teacher", cmd_teacher), ("student-pretrain", cmd_student_pretrain),
                     ("dagger", cmd_dagger)]:
        p = sub.add_parser(name, help=fn.__doc__)
        p.add_argument("--speed", type=float, required=True, help="target v_x, m/s")
        p.set_defaults(fn=fn)

    p = sub.add_parser("evaluate", help=cmd_evaluate.__doc__)
    p.add_argument("--policy", required=True, help="policy folder, e.g. data/models/student_3ms")
    p.add_argument("--speed", type=float, help="target v_x (default: the policy's)")
    p.add_argument("--episodes", type=int, default=100, help="experiments of 5 drones")
    p.add_argument("--seed", type=int, default=0, help="seed of fresh forests and jitter")
    p.add_argument("--density", type=float, help="cylinders per m^2 of fresh forests (0.04)")
    p.add_argument("--length", type=float, default=45.0, help="map length of fresh forests, m")
    p.add_argument("--forests", help="an .npz of forests instead of fresh ones")
    p.add_argument("--out", required=True, help="metrics JSON")
    p.add_argument("--trajectories", help="also write the first --keep trajectories here")
    p.add_argument("--keep", type=int, default=0, help="episodes whose trajectories to keep")
    p.add_argument("--threads", type=int, default=2, help="torch threads")
    p.set_defaults(fn=cmd_evaluate)

    p = sub.add_parser("density", help=cmd_density.__doc__)
    p.add_argument("--speed", type=float, required=True, help="target v_x, m/s")
    p.set_defaults(fn=cmd_density)
    sub.add_parser("table2", help=cmd_table2.__doc__).set_defaults(fn=cmd_table2)
    sub.add_parser("figures", help=cmd_figures.__doc__).set_defaults(fn=cmd_figures)
    p = sub.add_parser("smoke", help=cmd_smoke.__doc__)
    p.add_argument("--keep", help="run in this folder and keep it (default: a temporary one)")
    p.set_defaults(fn=cmd_smoke)

    args = parser.parse_args(argv)
    try:
        args.fn(args)
    except (ValueError, FileNotFoundError) as exc:
        raise SystemExit(f"error: {exc}") from exc


if __name__ == "__main__":
    main()
