#!/usr/bin/python3
"""Stream 1 trained by PyTorch: the yardstick for RoadCast's own trainer.

The same network as RoadCast's stream 1 with its direct head (an LSTM encoder over the observed
steps, a linear head from its final hidden state to every future step's bivariate Gaussian of
every mode, another to the modes' logits; with lanes, both heads also read a ReLU layer over the
lanes beside the hidden state), on the same inputs and windows: those that
`roadcast-train --export-samples DIR` wrote, with the model file it wrote there, whose
architecture and normalization this keeps. Trained for a wall time, it writes its weights into a
RoadCast model file, which `roadcast-eval` scores and the services serve like any other.

The loss is winner takes all, as RoadCast's: the mode whose means lie closest to the truth (least
summed displacement) wins a sample; its Gaussian NLL in metres after a warm-up of its means'
squared error, plus the cross-entropy of the logits against the winner. With --anchor-margin, mode 0
also learns every sample (RoadCast's anchored_first_mode). Adam, the learning rate falling
linearly over the wall time to a tenth, gradients clipped to a norm of 10, batches of 64: the
defaults of RoadCast's TrainingSchedule. The kept weights are those of the least validation FDE
of the most likely mode (select_best_by: MOST_LIKELY_FDE).

Needs Debian's python3-torch, python3-protobuf and protobuf-compiler (tools/setup-deps.sh
python3-torch python3-protobuf); for a fair speed, libopenblas0-pthread.

  /usr/bin/python3 tools/train/stream1_yardstick.py --samples DIR --out MODEL [--seconds 1200]
      [--threads 1] [--anchor-margin 0.2] [--golden FILE]
"""
import argparse
import math
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
import torch

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
GAUSSIAN = 5  # per mode and step: mu_x, mu_y, log sigma_x, log sigma_y, raw rho
RHO_LIMIT = 1.0 - 1e-6


def model_pb2():
    """RoadCast's model.proto compiled for Python here (generated code is never committed)."""
    out = tempfile.mkdtemp(prefix="roadcast-yardstick-")
    protos = [f"{ROOT}/proto/{name}.proto" for name in ("model", "map_based_config", "field_bounds")]
    subprocess.run(["protoc", f"--proto_path={ROOT}/proto", f"--python_out={out}", *protos], check=True)
    sys.path.insert(0, out)
    import model_pb2 as generated  # noqa: E402

    return generated


def fnv1a(h, data):
    for byte in data:
        h = ((h ^ byte) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


def weights_checksum(file):
    """nn::weights_checksum: FNV-1a over each tensor's name, shape (two uint32) and values (doubles)."""
    h = 1469598103934665603
    for t in file.weights:
        h = fnv1a(h, t.name.encode())
        h = fnv1a(h, np.array([t.rows, t.cols], dtype="<u4").tobytes())
        h = fnv1a(h, np.asarray(t.values, dtype="<f8").tobytes())
    return h


class Stream1(torch.nn.Module):
    def __init__(self, inputs, hidden, steps, modes, lanes=0, lane_hidden=0):
        super().__init__()
        self.steps, self.modes = steps, modes
        self.encoder = torch.nn.LSTM(inputs, hidden)
        # nn::LstmEncoderDecoder's context: the heads read [h; relu(C lanes + c)].
        self.lanes = torch.nn.Linear(lanes, lane_hidden) if lanes > 0 else None
        context = hidden + (lane_hidden if lanes > 0 else 0)
        self.head = torch.nn.Linear(context, steps * modes * GAUSSIAN)
        self.logits = torch.nn.Linear(context, modes)
        if lanes > 0:  # the heads start blind to the lanes, as RoadCast's (nn/lstm_encoder_decoder.h)
            with torch.no_grad():
                self.head.weight[:, hidden:] = 0
                self.logits.weight[:, hidden:] = 0

    def forward(self, x, lanes=None):  # x: batch x steps x inputs, lanes: batch x lane inputs, normalized
        _, (h, _) = self.encoder(x.transpose(0, 1))
        h = h[0]
        if self.lanes is not None:
            h = torch.cat([h, torch.relu(self.lanes(lanes))], 1)
        # RoadCast's head lays its rows out step-major, then mode, then the five outputs.
        return self.head(h).view(-1, self.steps, self.modes, GAUSSIAN), self.logits(h)


class Split:
    def __init__(self, folder, name, file, count=None):
        arch, norm = file.architecture, file.normalization
        inputs = np.load(f"{folder}/{name}_inputs.npy", mmap_mode="r")
        n = inputs.shape[0] if count is None else min(count, inputs.shape[0])
        pick = np.linspace(0, inputs.shape[0] - 1, n).astype(np.int64) if count is not None else slice(None)
        mean = np.asarray(norm.input_mean, dtype=np.float32)
        std = np.asarray(norm.input_std, dtype=np.float32)
        self.x = torch.from_numpy(((np.asarray(inputs[pick]) - mean) / std).astype(np.float32))
        velocity = np.asarray(np.load(f"{folder}/{name}_velocity.npy", mmap_mode="r")[pick])
        times = (np.arange(arch.predicted_steps, dtype=np.float32) + 1) * arch.step_s
        reference = velocity[:, None, :] * times[None, :, None] if arch.residual_over_constant_velocity else 0 * velocity[:, None, :]
        self.reference = torch.from_numpy(np.broadcast_to(reference, (len(velocity), arch.predicted_steps, 2)).astype(np.float32).copy())
        self.target = torch.from_numpy(np.asarray(np.load(f"{folder}/{name}_targets.npy", mmap_mode="r")[pick]).astype(np.float32))
        self.lanes = None
        if arch.lane_paths > 0:
            lanes = np.asarray(np.load(f"{folder}/{name}_lanes.npy", mmap_mode="r")[pick])
            lane_mean = np.asarray(norm.lane_mean, dtype=np.float32)
            lane_std = np.asarray(norm.lane_std, dtype=np.float32)
            self.lanes = torch.from_numpy(((lanes - lane_mean) / lane_std).astype(np.float32))

        # Modes on paths (lane_modes): each path at every future step, its points joined by straight
        # lines from the agent, as inference::lane_reference_m makes it.
        self.paths = None
        if arch.lane_paths > 0 and arch.lane_modes:
            paths, points, steps = arch.lane_paths, arch.lane_points, arch.predicted_steps
            raw = lanes.reshape(len(lanes), paths, 2 + 2 * points).astype(np.float32)
            at = [((q + 1) * steps + points - 1) // points - 1 for q in range(points)]
            join = np.zeros((steps, points + 1), dtype=np.float32)  # column 0: the agent at step -1
            for step in range(steps):
                q = next(q for q in range(points) if at[q] >= step)
                before = at[q - 1] if q > 0 else -1
                f = (step - before) / (at[q] - before)
                join[step, q] += 1 - f
                join[step, q + 1] += f
            corners = np.concatenate([np.zeros((len(raw), paths, 1, 2), np.float32), raw[:, :, 2:].reshape(len(raw), paths, points, 2)], 2)
            self.paths = torch.from_numpy(np.einsum("sq,npqd->npsd", join, corners).astype(np.float32))  # N x P x S x 2
            self.present = torch.from_numpy(raw[:, :, 0] > 0.5)

    def lanes_of(self, index):
        return None if self.lanes is None else self.lanes[index]

    def reference_of(self, index, modes):
        """Per sample, step and mode, what the mode's means are measured from (batch x steps x modes x 2)."""
        reference = self.reference[index][:, :, None, :].expand(-1, -1, modes, -1)
        if self.paths is None:
            return reference
        reference = reference.clone()
        for m in range(min(modes, self.paths.shape[1])):
            on_path = self.present[index, m][:, None, None]
            reference[:, :, m] = torch.where(on_path, self.paths[index, m], reference[:, :, m])
        return reference

    def __len__(self):
        return self.x.shape[0]


def gaussians(raw, reference, scale):
    """Means (m, agent frame), log sigmas (log m) and rho of the raw outputs, as Stream1Model maps them."""
    mu = raw[..., :2] * scale + reference
    log_sigma = raw[..., 2:4] + math.log(scale)
    rho = torch.tanh(raw[..., 4]).clamp(-RHO_LIMIT, RHO_LIMIT)
    return mu, log_sigma, rho


def nll(mu, log_sigma, rho, target):
    z = (target - mu) / log_sigma.exp()
    one_m = 1 - rho * rho
    q = z[..., 0] ** 2 + z[..., 1] ** 2 - 2 * rho * z[..., 0] * z[..., 1]
    return math.log(2 * math.pi) + log_sigma.sum(-1) + 0.5 * torch.log(one_m) + q / (2 * one_m)


def loss_of(net, split, index, scale, warm_up, anchor_margin):
    raw, logits = net(split.x[index], split.lanes_of(index))
    mu, log_sigma, rho = gaussians(raw, split.reference_of(index, net.modes), scale)
    target = split.target[index]
    displacement = (mu - target[:, :, None, :]).norm(dim=-1).sum(1)  # batch x modes
    anchored = anchor_margin is not None
    if anchored:  # the anchor keeps a sample unless another mode is closer by the margin
        displacement = torch.cat([displacement[:, :1] * (1 - anchor_margin), displacement[:, 1:]], 1)
    winner = displacement.argmin(1)
    rows = torch.arange(len(index))

    def assigned(mode):
        if warm_up:
            return ((mu[rows, :, mode] - target) ** 2).mean(-1).mean(1)
        return nll(mu[rows, :, mode], log_sigma[rows, :, mode], rho[rows, :, mode], target).mean(1)

    if anchored:
        loss = assigned(torch.zeros_like(winner)).mean() + (assigned(winner) * (winner != 0)).mean()
    else:
        loss = assigned(winner).mean()
    return loss + torch.nn.functional.cross_entropy(logits, winner)


@torch.no_grad()
def validation_errors(net, split, scale):
    """The most likely mode's ADE and FDE and the least FDE of the modes, metres."""
    ade = fde = min_fde = 0.0
    for start in range(0, len(split), 1024):
        index = torch.arange(start, min(start + 1024, len(split)))
        raw, logits = net(split.x[index], split.lanes_of(index))
        mu, _, _ = gaussians(raw, split.reference_of(index, net.modes), scale)
        error = (mu - split.target[index][:, :, None, :]).norm(dim=-1)  # batch x steps x modes
        best = logits.argmax(1)
        rows = torch.arange(len(index))
        ade += error[rows, :, best].mean(1).sum().item()
        fde += error[rows, -1, best].sum().item()
        min_fde += error[:, -1, :].min(1).values.sum().item()
    n = len(split)
    return ade / n, fde / n, min_fde / n


def store(net, file, pb):
    """The network's weights into the model file, under the names and shapes RoadCast's parameters have."""
    lstm = net.encoder
    values = {
        "W": lstm.weight_ih_l0,
        "U": lstm.weight_hh_l0,
        "b": (lstm.bias_ih_l0 + lstm.bias_hh_l0)[:, None],
    }
    tensors = []
    for t in file.weights:
        prefix, _, what = t.name.rpartition(".")
        if prefix.startswith("encoder"):
            value = values[what]
        elif prefix.startswith("direct_head"):
            value = net.head.weight if what == "A" else net.head.bias[:, None]
        elif prefix.startswith("summary_head"):
            value = net.logits.weight if what == "A" else net.logits.bias[:, None]
        elif prefix.startswith("context_encoder") and net.lanes is not None:
            value = net.lanes.weight if what == "A" else net.lanes.bias[:, None]
        else:
            raise SystemExit(f"the model file holds a tensor this network has not: {t.name}")
        value = value.detach().double().numpy()
        if value.shape != (t.rows, t.cols):
            raise SystemExit(f"{t.name}: {value.shape} here, {(t.rows, t.cols)} in the model file")
        tensor = pb.Tensor(name=t.name, rows=t.rows, cols=t.cols)
        tensor.values.extend(value.T.ravel().tolist())  # column-major
        tensors.append(tensor)
    del file.weights[:]
    file.weights.extend(tensors)
    file.weights_checksum = weights_checksum(file)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--samples", required=True, help="the folder roadcast-train --export-samples wrote")
    parser.add_argument("--out", required=True, help="the model file to write")
    parser.add_argument("--seconds", type=float, default=1200, help="wall time of the training, seconds (default 1200)")
    parser.add_argument("--threads", type=int, default=1, help="PyTorch's threads (default 1, as one core)")
    parser.add_argument("--batch", type=int, default=64, help="samples per optimizer step (default 64)")
    parser.add_argument("--learning-rate", type=float, default=0.003, help="Adam's, at the start (default 0.003)")
    parser.add_argument("--warm-up-steps", type=int, default=300, help="steps on the means' squared error first (default 300)")
    parser.add_argument("--anchor-margin", type=float,
                        help="mode 0 learns every sample too, and keeps one unless another mode is closer by this share "
                        "(RoadCast's anchored_first_mode and anchor_margin, 0.2 by default there); default: plain winner takes all")
    parser.add_argument("--validate-every", type=float, default=30, help="seconds between validations (default 30)")
    parser.add_argument("--validation-windows", type=int, default=2000, help="validation samples scored (default 2000)")
    parser.add_argument("--seed", type=int, default=1, help="of the weights and the batches (default 1)")
    parser.add_argument("--golden", help="also write the kept network's means and logits on the first 8 validation samples, as text")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    torch.manual_seed(args.seed)

    pb = model_pb2()
    file = pb.ModelFile()
    with open(f"{args.samples}/model.rcmodel", "rb") as f:
        file.ParseFromString(f.read())
    arch = file.architecture
    if arch.decoder != "direct" or arch.neighbours != 0:
        raise SystemExit("the yardstick trains stream 1 with the direct head and no neighbour slots")
    scale = file.normalization.output_scale_m
    train = Split(args.samples, "train", file)
    validation = Split(args.samples, "validation", file, args.validation_windows)
    lane_inputs = 0 if train.lanes is None else train.lanes.shape[1]
    net = Stream1(train.x.shape[2], arch.hidden_size, arch.predicted_steps, arch.modes, lane_inputs, arch.lane_hidden_size)
    optimizer = torch.optim.Adam(net.parameters(), lr=args.learning_rate)
    print(f"{len(train)} training samples, {len(validation)} validation; hidden {arch.hidden_size}, {arch.modes} modes, "
          f"{arch.lane_paths} lane paths, "
          f"{args.seconds:.0f} s on {args.threads} thread(s)", flush=True)

    generator = torch.Generator().manual_seed(args.seed)
    start = time.monotonic()
    best, best_state, step, last_validation = math.inf, None, 0, -math.inf
    while True:
        elapsed = time.monotonic() - start
        if elapsed - last_validation >= args.validate_every or elapsed >= args.seconds:
            ade, fde, min_fde = validation_errors(net, validation, scale)
            last_validation = elapsed
            if fde < best:
                best, best_state = fde, {k: v.clone() for k, v in net.state_dict().items()}
            print(f"{elapsed:7.0f} s  step {step:7d}  validation ADE {ade:.3f}  FDE {fde:.3f}  minFDE {min_fde:.3f} m", flush=True)
        if elapsed >= args.seconds:
            break
        for group in optimizer.param_groups:
            group["lr"] = args.learning_rate * (1 - 0.9 * elapsed / args.seconds)
        index = torch.randint(len(train), (args.batch,), generator=generator)
        loss = loss_of(net, train, index, scale, step < args.warm_up_steps, args.anchor_margin)
        optimizer.zero_grad()
        loss.backward()
        torch.nn.utils.clip_grad_norm_(net.parameters(), 10.0)
        optimizer.step()
        step += 1

    net.load_state_dict(best_state)
    store(net, file, pb)
    file.model_id = os.path.splitext(os.path.basename(args.out))[0]
    for name, value in (("fde_m", best), ("training_steps", step), ("training_sequences_per_s", step * args.batch / args.seconds)):
        file.metrics.add(name=name, split="validation" if name == "fde_m" else "train", value=value)
    with open(args.out, "wb") as f:
        f.write(file.SerializeToString())
    print(f"wrote {args.out}: {step} steps in {args.seconds:.0f} s ({step * args.batch / args.seconds:.0f} sequences/s), "
          f"kept validation FDE {best:.3f} m", flush=True)
    if args.golden:
        first = Split(args.samples, "validation", file)
        with torch.no_grad():
            index = torch.arange(min(8, len(first)))
            raw, logits = net(first.x[index], first.lanes_of(index))
            mu, _, _ = gaussians(raw, first.reference_of(index, net.modes), scale)
        with open(args.golden, "w") as f:
            f.write("# per validation sample: its modes' logits, then per mode and step the mean x y (m, agent frame)\n")
            for j in index.tolist():
                f.write(" ".join(f"{v:.7g}" for v in logits[j].tolist()) + "\n")
                f.write(" ".join(f"{v:.7g}" for v in mu[j].permute(1, 0, 2).reshape(-1).tolist()) + "\n")


if __name__ == "__main__":
    main()
