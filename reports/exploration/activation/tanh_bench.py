"""Time torch's activations against one [256, 256] layer on a PPO minibatch (6,250 x 256), 1 thread.

    python reports/exploration/activation/tanh_bench.py
"""
import time

import torch

torch.set_num_threads(1)
x, w, b = torch.randn(6250, 256), torch.randn(256, 256), torch.randn(256)


def ms_per_call(f, n: int = 50) -> float:
    f()
    start = time.perf_counter()
    for _ in range(n):
        f()
    return (time.perf_counter() - start) / n * 1e3


for name, f in [("tanh", lambda: torch.tanh(x)),
                ("tanh(out=)", lambda: torch.tanh(x, out=torch.empty_like(x))),
                ("sigmoid", lambda: torch.sigmoid(x)), ("relu", lambda: torch.relu(x)),
                ("exp", lambda: torch.exp(x)),
                ("linear 256->256", lambda: torch.nn.functional.linear(x, w, b)),
                ("tanh float64", lambda: torch.tanh(x.double()))]:
    print(f"{name} {ms_per_call(f):.2f}")
print("CPU capability:", torch.backends.cpu.get_cpu_capability())
