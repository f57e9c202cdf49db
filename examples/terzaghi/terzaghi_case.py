"""The Terzaghi case as run by load.in, read back from its output folders: the
drained oedometric modulus M (platen travel of the drained run), the fix's porosity at
the load step, drainage length H, c_v, p0, and the analytic solution (PHYSICS 6.5).
Shared by examples/terzaghi/plot.py and unittest/porepressure/check_terzaghi.py."""
import math
import numpy as np
import poresp_io as io

# the parameters of load.in
Q, KF, K, MU, DT = 2e4, 2e5, 3e-12, 1e-3, 2e-6


class Case:
    def __init__(self, drained_dir, coupled_dir):
        d = io.thermo(f"{drained_dir}/log.lammps")
        self.zc = [c for c in d if c.endswith("wzhi[1]")][0]
        self.H0 = d[self.zc][0]
        # drained oedometric modulus from the platen travel (same measure as the settlement)
        self.M = Q / ((d[self.zc][0] - d[self.zc][-1]) / self.H0)
        self.t = io.thermo(f"{coupled_dir}/log.lammps")
        self.n = self.t[[c for c in self.t if c.endswith("pp[6]")][0]][0]
        self.step0 = int(self.t["Step"][0])
        first = io.dump(f"{coupled_dir}/prof.{self.step0}.txt")
        # drainage boundary: mean height of the drained layer at the load step;
        # impermeable base: the base wall at z = 0 (the kernel is truncated there)
        self.z_drain = float(np.mean(first["z"][first["z"] > first["z"].max() - 0.0008]))
        self.z_base = 0.0
        self.H = self.z_drain - self.z_base
        self.cv = (K / MU) / (1.0 / self.M + self.n / KF)
        self.p0 = Q * (1.0 / self.M) / (1.0 / self.M + self.n / KF)

    def T(self, step):
        return self.cv * (step - self.step0) * DT / self.H ** 2

    def pressure(self, depth, T):
        """p(depth, T), depth below the drainage boundary (array)."""
        depth = np.asarray(depth, dtype=float)
        s = np.zeros_like(depth)
        for m in range(100):
            a = (2 * m + 1) * math.pi
            s += 4 * self.p0 / a * np.sin(a * depth / (2 * self.H)) * math.exp(-a * a * T / 4)
        return np.where(depth > 0, s, 0.0)

    @staticmethod
    def degree(T):
        return 1 - sum(8 / ((2 * m + 1) * math.pi) ** 2 * math.exp(-((2 * m + 1) * math.pi) ** 2 * T / 4)
                       for m in range(200))

    def settlement(self, T):
        """s = H0/M (q - p0 (1 - U(T))): skeleton strain of the measured M."""
        return self.H0 / self.M * (Q - self.p0 * (1 - self.degree(T)))

    def layer_means(self, dump, width=1e-3):
        """(z, p) means over horizontal slabs of the given width with >= 10 particles."""
        z, p = dump["z"], dump["f_pp[1]"]
        edges = np.arange(self.z_base, self.z_drain + width, width)
        out = []
        for lo, hi in zip(edges[:-1], edges[1:]):
            sel = (z >= lo) & (z < hi)
            if sel.sum() >= 10:
                out.append((z[sel].mean(), p[sel].mean()))
        return np.array(out)
