"""Behavioral cloning in PyTorch on `bench demos` output, evaluated through the Python environments.

    build/bench/bench demos --task metaworld/drawer-close --episodes 25 --out out/drawer.hdf5
    PYTHONPATH=build/python python3 python/examples/train_bc.py --demos out/drawer.hdf5
    PYTHONPATH=build/python python3 python/examples/train_bc.py --demos out/drawer.hdf5 --encoder vit_b16.pt

Without --encoder the policy sees the privileged state (object_state and proprio, as `bench run
--config upper-bound`); with --encoder a frozen TorchScript encoder (the torchscript=PATH format of
docs/encoders.md: float32 NCHW RGB in [0, 1] in, (N, D) out) embeds each camera's image and the
policy sees the embeddings and proprio. An MLP regresses the expert's actions (mean squared error);
it is then evaluated on `bench run`'s evaluation seeds with its success rule (motionbench.evaluate).
"""

import argparse
import json

import numpy as np
import torch

import motionbench


def embed(encoder, images, batch=64):
    """(N, D) float32 embeddings of (N, H, W, 3) uint8 frames."""
    out = []
    with torch.no_grad():
        for i in range(0, len(images), batch):
            x = torch.from_numpy(np.ascontiguousarray(images[i:i + batch])).permute(0, 3, 1, 2).float() / 255.0
            out.append(encoder(x).float())
    return torch.cat(out).numpy()


def inputs(obs, cameras, encoder):
    """The policy input rows of observations (a dict of arrays with a leading step axis)."""
    parts = [embed(encoder, obs[c + "_image"]) for c in cameras] if encoder else [obs["object_state"]]
    parts.append(obs["proprio"])
    return np.concatenate([np.asarray(p, np.float32) for p in parts], axis=1)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--demos", required=True, help="a `bench demos` HDF5 file")
    p.add_argument("--encoder", help="a TorchScript encoder file (default: privileged state)")
    p.add_argument("--steps", type=int, default=3000, help="training steps")
    p.add_argument("--lr", type=float, default=1e-3)
    p.add_argument("--episodes", type=int, default=50, help="evaluation episodes")
    p.add_argument("--run-seed", type=int, default=0, help="seeds the network and picks bench run's evaluation seeds")
    a = p.parse_args()
    torch.manual_seed(a.run_seed)
    torch.set_num_threads(1)

    encoder = torch.jit.load(a.encoder).eval() if a.encoder else None
    demos = motionbench.load_demos(a.demos, images=encoder is not None)
    args = json.loads(demos["env_args"])
    env = motionbench.make(demos["env"], view=demos["view"], mark=demos["marker"],
                           size=args.get("image_width", 224), images=encoder is not None)
    cameras = env.task_info["cameras"]

    x = np.concatenate([inputs(d["obs"], cameras, encoder) for d in demos["demos"]])
    y = np.concatenate([d["actions"] for d in demos["demos"]])
    mean, std = x.mean(0), x.std(0) + 1e-6
    xt, yt = torch.from_numpy((x - mean) / std), torch.from_numpy(y)
    net = torch.nn.Sequential(torch.nn.Linear(x.shape[1], 256), torch.nn.ReLU(), torch.nn.Linear(256, 256),
                              torch.nn.ReLU(), torch.nn.Linear(256, y.shape[1]), torch.nn.Tanh())
    opt = torch.optim.Adam(net.parameters(), lr=a.lr)
    for step in range(a.steps):
        idx = torch.randint(0, len(xt), (min(256, len(xt)),))
        loss = torch.nn.functional.mse_loss(net(xt[idx]), yt[idx])
        opt.zero_grad()
        loss.backward()
        opt.step()
    print(f"{len(demos['demos'])} demos, {len(x)} samples, input {x.shape[1]}, final loss {loss.item():.5f}")

    def policy(obs):
        row = inputs({k: v[None] for k, v in obs.items()}, cameras, encoder)
        with torch.no_grad():
            return net(torch.from_numpy((row - mean) / std))[0].numpy()

    seeds = motionbench.evaluation_seeds(a.episodes, run_seed=a.run_seed)
    result = motionbench.evaluate(env, policy, seeds)
    print(f"{demos['env']}: {result['successes']} of {len(seeds)} evaluation episodes succeeded "
          f"(seeds {seeds[0]}..{seeds[-1]})")


if __name__ == "__main__":
    main()
