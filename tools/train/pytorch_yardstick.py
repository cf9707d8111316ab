#!/usr/bin/python3
"""PyTorch's training speed on RoadCast's two networks: the yardstick for bench_training.

The same networks, shapes, losses and optimizer as tests/bench/bench_training.cc, Adam, on batches
of 64, 256 and 1,024. Stream 1, the served network: an LSTM encoder over 19 steps of 4 inputs,
hidden 48, a linear head from its final hidden state to 30 future steps of 6 modes' bivariate
Gaussians (5 outputs each) and another to the 6 modes' logits; loss: every mode's Gaussian NLL
(averaged) plus the logits' cross-entropy against mode 0. Stream 2: an LSTM encoder over 20 steps
of 4 inputs, hidden 32, a linear head from its final hidden state to 30 future steps of 4
coordinates, MSE. Prints and writes (--json) sequences per second, the median of --repeats
timings, for float32 and float64 on one thread and on all cores. Needs Debian's python3-torch and,
for a fair figure, libopenblas0-pthread (without it PyTorch falls back to the reference BLAS);
not part of CI.

  /usr/bin/python3 tools/train/pytorch_yardstick.py [--json FILE]
"""
import argparse
import json
import math
import os
import statistics
import time

import torch

BATCHES = (64, 256, 1024)
FUTURE = 30
MODES = 6


class DirectMultimodal(torch.nn.Module):
    def __init__(self, inputs, hidden):
        super().__init__()
        self.encoder = torch.nn.LSTM(inputs, hidden)
        self.head = torch.nn.Linear(hidden, FUTURE * MODES * 5)
        self.logits = torch.nn.Linear(hidden, MODES)

    def forward(self, x):  # x: steps x batch x inputs
        _, (h, _) = self.encoder(x)
        h = h[0]
        # FUTURE x batch x MODES x 5, as RoadCast's head lays out its rows (step-major, then mode)
        return self.head(h).view(-1, FUTURE, MODES, 5).transpose(0, 1), self.logits(h)


def multimodal_loss(out, target):
    raw, logits = out
    nll = gaussian_nll(raw, target.unsqueeze(2).expand(-1, -1, MODES, -1))
    labels = torch.zeros(logits.shape[0], dtype=torch.long)
    return nll + torch.nn.functional.cross_entropy(logits, labels)


class Direct(torch.nn.Module):
    def __init__(self, inputs, hidden, outputs):
        super().__init__()
        self.encoder = torch.nn.LSTM(inputs, hidden)
        self.head = torch.nn.Linear(hidden, FUTURE * outputs)
        self.outputs = outputs

    def forward(self, x):  # x: steps x batch x inputs
        _, (h, _) = self.encoder(x)
        return self.head(h[0]).view(-1, FUTURE, self.outputs).transpose(0, 1)  # FUTURE x batch x outputs


def gaussian_nll(raw, target):
    mx, my, lsx, lsy, r = raw.unbind(-1)
    rho = torch.tanh(r).clamp(-1 + 1e-6, 1 - 1e-6)
    zx = (target[..., 0] - mx) / torch.exp(lsx)
    zy = (target[..., 1] - my) / torch.exp(lsy)
    one_m = 1 - rho * rho
    q = zx * zx + zy * zy - 2 * rho * zx * zy
    return (math.log(2 * math.pi) + lsx + lsy + 0.5 * torch.log(one_m) + q / (2 * one_m)).mean()


def sequences_per_s(stream, dtype, batch, steps, repeats):
    torch.manual_seed(1)
    if stream == 1:
        net, observed, target_dim, loss_fn = DirectMultimodal(4, 48), 19, 2, multimodal_loss
    else:
        net, observed, target_dim, loss_fn = Direct(4, 32, 4), 20, 4, torch.nn.functional.mse_loss
    net = net.to(dtype)
    adam = torch.optim.Adam(net.parameters(), lr=1e-3)
    x = torch.randn(observed, batch, 4, dtype=dtype)
    y = torch.randn(FUTURE, batch, target_dim, dtype=dtype)

    def step():
        adam.zero_grad()
        loss_fn(net(x), y).backward()
        adam.step()

    for _ in range(5):
        step()
    timings = []
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(steps):
            step()
        timings.append(steps * batch / (time.perf_counter() - start))
    return statistics.median(timings)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", help="write the figures here")
    parser.add_argument("--steps", type=int, default=40, help="training steps per timing")
    parser.add_argument("--repeats", type=int, default=3, help="timings; the median is reported")
    args = parser.parse_args()
    cores = os.cpu_count() or 1
    results = []
    for threads in sorted({1, cores}):
        torch.set_num_threads(threads)
        for stream in (1, 2):
            for dtype in (torch.float32, torch.float64):
                for batch in BATCHES:
                    rate = sequences_per_s(stream, dtype, batch, args.steps, args.repeats)
                    kind = str(dtype).replace("torch.", "")
                    name = f"pytorch {torch.__version__} stream {stream} {kind} {threads} thread{'s' if threads > 1 else ''} batch {batch}"
                    print(f"{name}: {rate:.0f} sequences/s", flush=True)
                    results.append({"name": name, "stream": stream, "dtype": kind, "threads": threads, "batch": batch,
                                    "sequences_per_s": rate})
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"torch": torch.__version__, "results": results}, f, indent=1)


if __name__ == "__main__":
    main()
