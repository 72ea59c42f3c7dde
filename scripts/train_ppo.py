"""Train Stable-Baselines3 PPO on MiroSot/GoToBall-v0 and plot its learning curve.

The proof that the env's rewards and observations can be learned from: every
``--eval-every`` steps the deterministic policy plays ``--eval-episodes`` episodes with fixed
seeds (the same ones each time); the plot shows their success rate and mean return against
the training steps, beside the random policy's success rate on the same seeds.

Needs the ``rl`` extra (stable-baselines3, which brings torch) and the ``plot`` extra:

    pip install ".[rl,plot]"
    python scripts/train_ppo.py [--steps 400000] [--seed 0] [--out docs/ppo_gotoball.png]
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import gymnasium as gym
import numpy as np

import mirosot_sim  # noqa: F401  (registers the ids)

ENV_ID = "MiroSot/GoToBall-v0"


def evaluate(policy, episodes: int, seed0: int = 10_000) -> tuple[float, float]:
    """(success rate, mean return) of ``policy(obs) -> action`` on fixed seeds."""
    env = gym.make(ENV_ID)
    wins, returns = 0, []
    for k in range(episodes):
        obs, _ = env.reset(seed=seed0 + k)
        total, done = 0.0, False
        while not done:
            obs, r, term, trunc, info = env.step(policy(obs))
            total += float(r)
            done = term or trunc
        wins += bool(info["is_success"])
        returns.append(total)
    env.close()
    return wins / episodes, float(np.mean(returns))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--steps", type=int, default=400_000, help="env steps of training")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--envs", type=int, default=8, help="envs stepped in turn (one process)")
    ap.add_argument("--eval-every", type=int, default=25_000)
    ap.add_argument("--eval-episodes", type=int, default=50)
    ap.add_argument("--out", default="docs/ppo_gotoball.png")
    ap.add_argument("--plot-only", metavar="JSON", help="redraw the plot of a finished run")
    args = ap.parse_args()
    if args.plot_only:
        plot(json.loads(Path(args.plot_only).read_text()), Path(args.out))
        return

    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import VecNormalize

    torch.set_num_threads(1)  # one core: the machine is shared
    # render_mode None: SB3 would ask for rgb_array frames, which training never draws
    venv = make_vec_env(ENV_ID, n_envs=args.envs, seed=args.seed, env_kwargs={"render_mode": None})
    # running mean / std of the observations: the ego-centric distances that matter at the
    # ball are a few hundredths of the pitch diagonal, too small for a raw MLP input
    venv = VecNormalize(venv, norm_obs=True, norm_reward=True, gamma=0.99)
    model = PPO(
        "MlpPolicy",
        venv,
        n_steps=256,
        batch_size=256,
        n_epochs=5,
        learning_rate=3e-4,
        gamma=0.99,
        gae_lambda=0.95,
        ent_coef=0.0,
        policy_kwargs={"net_arch": [128, 128]},
        seed=args.seed,
        verbose=0,
        device="cpu",
    )

    def act(obs):
        return model.predict(venv.normalize_obs(obs), deterministic=True)[0]

    rng = np.random.default_rng(args.seed)
    space = venv.action_space
    random_rate, _ = evaluate(
        lambda obs: rng.uniform(space.low, space.high).astype(np.float32), args.eval_episodes
    )
    curve: list[tuple[int, float, float, float]] = []  # steps, wall s, success, return
    t0 = time.perf_counter()

    class Eval(BaseCallback):
        def __init__(self):
            super().__init__()
            self.next = 0

        def _on_step(self) -> bool:
            if self.num_timesteps >= self.next:
                rate, ret = evaluate(act, args.eval_episodes)
                wall = time.perf_counter() - t0
                curve.append((self.num_timesteps, wall, rate, ret))
                print(
                    f"steps {self.num_timesteps:8d}  wall {wall:7.1f} s  success "
                    f"{rate:5.1%}  mean return {ret:7.2f}",
                    flush=True,
                )
                self.next += args.eval_every
            return True

    model.learn(total_timesteps=args.steps, callback=Eval())
    rate, ret = evaluate(act, args.eval_episodes)
    wall = time.perf_counter() - t0
    curve.append((model.num_timesteps, wall, rate, ret))
    print(
        f"final: {model.num_timesteps} steps in {wall:.0f} s wall: success {rate:.1%} over "
        f"{args.eval_episodes} episodes (random policy {random_rate:.1%})"
    )

    out = Path(args.out)
    data = {
        "steps": [c[0] for c in curve],
        "wall_s": [c[1] for c in curve],
        "success": [c[2] for c in curve],
        "mean_return": [c[3] for c in curve],
        "random_success": random_rate,
        "episodes": args.eval_episodes,
    }
    out.parent.mkdir(parents=True, exist_ok=True)
    out.with_suffix(".json").write_text(json.dumps(data, indent=1))
    plot(data, out)
    print(f"wrote {out} and {out.with_suffix('.json')}")


def plot(data: dict, out: Path) -> None:
    """The learning curve: success rate and mean return against training steps."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    steps = [s / 1000 for s in data["steps"]]
    fig, ax = plt.subplots(figsize=(6, 3.4), dpi=100)
    ax.plot(steps, [100 * v for v in data["success"]], "o-", color="tab:blue", label="PPO success")
    ax.axhline(100 * data["random_success"], color="tab:gray", ls="--", label="random policy")
    ax.set_xlabel("training env steps (thousands)")
    ax.set_ylabel("success rate (%)", color="tab:blue")
    ax.set_ylim(0, 100)
    ax2 = ax.twinx()
    ax2.plot(steps, data["mean_return"], "s-", color="tab:orange", ms=3, label="mean return")
    ax2.set_ylabel("mean return", color="tab:orange")
    episodes = data.get("episodes", 50)
    ax.set_title(f"PPO on {ENV_ID}, {episodes} fixed-seed episodes a point", fontsize=10)
    lines = ax.get_legend_handles_labels()[0] + ax2.get_legend_handles_labels()[0]
    ax.legend(lines, [h.get_label() for h in lines], loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)


if __name__ == "__main__":
    main()
