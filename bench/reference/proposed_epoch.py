#!/usr/bin/python3
"""The proposed model in PyTorch, for timing against PairLab: an LSTMCell loop fed
[x_f, y_hat_{f-1}], a linear head whose output (scaled per dimension) is added to the previous
generated pose, and the proposed loss (masked MSE on the normalised relative representation
plus MSE on absolute positions summed along the Kinect v2 tree), BPTT through the feedback,
global-norm clipping and Adam. Trains one epoch of random data with the sizes given and prints
`reference_epoch_seconds=X`. Sizes default to the paper's split: 477 clips, 120 frames,
hidden 256, batch 32 (15 mini-batches)."""
import argparse
import time

import torch

PARENT = [-1, 0, 20, 2, 20, 4, 5, 6, 20, 8, 9, 10, 0, 12, 13, 14, 0, 16, 17, 18, 1, 7, 6, 11, 10]


def order():
    out = [0]
    k = 0
    while k < len(out):
        out += [j for j in range(len(PARENT)) if PARENT[j] == out[k]]
        k += 1
    return out


def to_absolute(rel, mean, std):
    # rel: [B, 3J] normalised relative representation -> absolute positions [B, J, 3]
    r = (rel * std + mean).view(rel.shape[0], -1, 3)
    pos = [None] * r.shape[1]
    for j in order():
        pos[j] = r[:, j] if PARENT[j] < 0 else pos[PARENT[j]] + r[:, j]
    return torch.stack(pos, 1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--clips", type=int, default=477)
    ap.add_argument("--frames", type=int, default=120)
    ap.add_argument("--hidden", type=int, default=256)
    ap.add_argument("--batch", type=int, default=32)
    args = ap.parse_args()
    torch.set_num_threads(1)
    torch.manual_seed(1)
    J = len(PARENT)
    D = 3 * J
    x = torch.randn(args.clips, args.frames, D)
    y = torch.randn(args.clips, args.frames, D)
    absy = torch.randn(args.clips, args.frames, J, 3)
    mean, std, scale = torch.zeros(D), torch.ones(D) * 0.1, torch.ones(D) * 0.05
    cell = torch.nn.LSTMCell(2 * D, args.hidden)
    head = torch.nn.Linear(args.hidden, D)
    opt = torch.optim.Adam(list(cell.parameters()) + list(head.parameters()), lr=1e-3)
    start = time.perf_counter()
    for s in range(0, args.clips, args.batch):
        xb, yb, ab = x[s:s + args.batch], y[s:s + args.batch], absy[s:s + args.batch]
        B = xb.shape[0]
        h = torch.zeros(B, args.hidden)
        c = torch.zeros(B, args.hidden)
        prev = yb[:, 0]
        loss = 0.0
        for f in range(1, args.frames):
            h, c = cell(torch.cat([xb[:, f], prev], 1), (h, c))
            prev = prev + scale * head(h)
            loss = loss + ((prev - yb[:, f]) ** 2).mean() + \
                ((to_absolute(prev, mean, std) - ab[:, f]) ** 2).mean() / 0.01
        opt.zero_grad()
        (loss / (args.frames - 1)).backward()
        torch.nn.utils.clip_grad_norm_(list(cell.parameters()) + list(head.parameters()), 1.0)
        opt.step()
    print(f"reference_epoch_seconds={time.perf_counter() - start:.3f}")


if __name__ == "__main__":
    main()
