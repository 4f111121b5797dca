#!/usr/bin/python3
"""Writes tests/trainer/data/lstm_cell_fixture.json: an nn.LSTMCell loop on fixed weights and
inputs, its hidden states, and the gradients of a fixed linear loss sum_t <h_t, R_t> with
respect to the weights, the biases and the inputs. The C++ test compares PairLab's LSTM
against it (no Python at test time). Run: /usr/bin/python3 tools/make_lstm_fixture.py (Debian python3-torch)"""
import json
import pathlib

import torch

torch.manual_seed(20261213)
I, H, B, T = 3, 4, 2, 5
cell = torch.nn.LSTMCell(I, H).double()
x = torch.randn(T, B, I, dtype=torch.float64, requires_grad=True)
r = torch.randn(T, B, H, dtype=torch.float64)
h = torch.zeros(B, H, dtype=torch.float64)
c = torch.zeros(B, H, dtype=torch.float64)
hs = []
for t in range(T):
    h, c = cell(x[t], (h, c))
    hs.append(h)
loss = sum((hs[t] * r[t]).sum() for t in range(T))
loss.backward()

def rows(m):
    return m.detach().tolist()

out = {
    "input": I, "hidden": H, "batch": B, "steps": T,
    "weight_ih": rows(cell.weight_ih), "weight_hh": rows(cell.weight_hh),
    "bias_ih": rows(cell.bias_ih), "bias_hh": rows(cell.bias_hh),
    "x": rows(x), "r": rows(r), "h": [rows(v) for v in hs], "loss": loss.item(),
    "grad_weight_ih": rows(cell.weight_ih.grad), "grad_weight_hh": rows(cell.weight_hh.grad),
    "grad_bias": rows(cell.bias_ih.grad), "grad_x": rows(x.grad),
    "torch_version": torch.__version__,
}
path = pathlib.Path(__file__).resolve().parent.parent / "tests/trainer/data/lstm_cell_fixture.json"
path.write_text(json.dumps(out, indent=1) + "\n")
print("wrote", path)
