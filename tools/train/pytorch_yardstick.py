#!/usr/bin/python3
"""PyTorch's training speed on RoadCast's two networks: the yardstick for bench_training.

The same networks, shapes, losses and optimizer as tests/bench/bench_training.cc: an LSTM encoder
over the observed steps, an LSTM decoder fed the encoder's final hidden state at each of 30 future
steps, a linear head; batch 64; stream 1: 19 steps of 4 inputs, hidden 48, bivariate Gaussian NLL
(5 outputs); stream 2: 20 steps of 4 inputs, hidden 32, MSE on 4 outputs; Adam. Prints and writes
(--json) sequences per second, the median of --repeats timings, for float32 and float64 on one
thread and on all cores. Needs Debian's python3-torch; not part of CI.

  /usr/bin/python3 tools/train/pytorch_yardstick.py [--json FILE]
"""
import argparse
import json
import math
import os
import statistics
import time

import torch

BATCH = 64
FUTURE = 30


class EncoderDecoder(torch.nn.Module):
    def __init__(self, inputs, hidden, outputs):
        super().__init__()
        self.encoder = torch.nn.LSTM(inputs, hidden)
        self.decoder = torch.nn.LSTM(hidden, hidden)
        self.head = torch.nn.Linear(hidden, outputs)

    def forward(self, x):  # x: steps x batch x inputs
        _, (h, _) = self.encoder(x)
        decoded, _ = self.decoder(h.expand(FUTURE, -1, -1).contiguous())
        return self.head(decoded)  # FUTURE x batch x outputs


def gaussian_nll(raw, target):
    mx, my, lsx, lsy, r = raw.unbind(-1)
    rho = torch.tanh(r).clamp(-1 + 1e-6, 1 - 1e-6)
    zx = (target[..., 0] - mx) / torch.exp(lsx)
    zy = (target[..., 1] - my) / torch.exp(lsy)
    one_m = 1 - rho * rho
    q = zx * zx + zy * zy - 2 * rho * zx * zy
    return (math.log(2 * math.pi) + lsx + lsy + 0.5 * torch.log(one_m) + q / (2 * one_m)).mean()


def sequences_per_s(stream, dtype, steps, repeats):
    torch.manual_seed(1)
    if stream == 1:
        net, observed, target_dim, loss_fn = EncoderDecoder(4, 48, 5), 19, 2, gaussian_nll
    else:
        net, observed, target_dim, loss_fn = EncoderDecoder(4, 32, 4), 20, 4, torch.nn.functional.mse_loss
    net = net.to(dtype)
    adam = torch.optim.Adam(net.parameters(), lr=1e-3)
    x = torch.randn(observed, BATCH, 4, dtype=dtype)
    y = torch.randn(FUTURE, BATCH, target_dim, dtype=dtype)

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
        timings.append(steps * BATCH / (time.perf_counter() - start))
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
                rate = sequences_per_s(stream, dtype, args.steps, args.repeats)
                name = f"pytorch {torch.__version__} stream {stream} {str(dtype).replace('torch.', '')} {threads} thread{'s' if threads > 1 else ''}"
                print(f"{name}: {rate:.0f} sequences/s", flush=True)
                results.append({"name": name, "stream": stream, "dtype": str(dtype).replace("torch.", ""),
                                "threads": threads, "sequences_per_s": rate})
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"torch": torch.__version__, "results": results}, f, indent=1)


if __name__ == "__main__":
    main()
