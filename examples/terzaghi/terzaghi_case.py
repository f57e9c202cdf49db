"""The Terzaghi case as run by load.in, read back from its output folders: the
drained oedometric modulus M (platen travel of the drained run), the fix's porosity at
the load step, drainage length H, c_v, p0, and the analytic solution (PHYSICS 6.5).
Shared by examples/terzaghi/plot.py and unittest/porepressure/check_terzaghi.py."""
import math
import os
import numpy as np
import poresp_io as io

# the parameters of load.in
Q, KF, K, MU, DT, NRAMP = 2e4, 2e5, 3e-12, 1e-3, 2e-6, 500


class Case:
    def __init__(self, drained_dir, coupled_dir):
        d = io.thermo(f"{drained_dir}/log.lammps")
        self.zc = [c for c in d if c.endswith("wzhi[1]")][0]
        self.H0 = d[self.zc][0]
        # drained oedometric modulus from the platen travel (same measure as the settlement)
        self.M = Q / ((d[self.zc][0] - d[self.zc][-1]) / self.H0)
        self.t = io.thermo(f"{coupled_dir}/log.lammps")
        self.K = K
        with open(f"{coupled_dir}/log.lammps", errors="replace") as fh:  # the permeability the deck used
            for line in fh:
                w = line.split()
                if "sp/porepressure" in w and "permeability" in w:
                    try:  # the echo before variable substitution shows ${perm}
                        self.K = float(w[w.index("permeability") + 1])
                        break
                    except ValueError:
                        continue
        self.n = self.t[[c for c in self.t if c.endswith("pp[6]")][0]][0]
        self.step0 = int(self.t["Step"][0])
        # drainage boundary: the porous platen (drained_wall), its plane at the load step;
        # impermeable base: the base wall at z = 0 (the kernel is truncated there)
        self.z_drain = self.t[self.zc][0]
        self.z_base = 0.0
        self.H = self.z_drain - self.z_base
        self.cv = (self.K / MU) / (1.0 / self.M + self.n / KF)
        self.p0 = Q * (1.0 / self.M) / (1.0 / self.M + self.n / KF)
        self.Tr = self.T(self.step0 + NRAMP)

    def T(self, step):
        return self.cv * (np.asarray(step) - self.step0) * DT / self.H ** 2

    def _ramp(self, a, T):
        """Mode a of the step solution, exp(-a^2 T / 4), superposed over the linear load
        ramp 0 <= tau <= Tr (Duhamel): the mean of exp(-a^2 (T - tau) / 4) over the part
        of the ramp applied by T, times the load fraction applied."""
        if self.Tr <= 0.0:
            return math.exp(-a * a * T / 4)
        T1 = min(T, self.Tr)
        return (math.exp(-a * a * (T - T1) / 4) - math.exp(-a * a * T / 4)) / (a * a * self.Tr / 4)

    def load_fraction(self, T):
        return 1.0 if self.Tr <= 0.0 else min(1.0, T / self.Tr)

    def pressure(self, depth, T):
        """p(depth, T), depth below the drainage boundary (array)."""
        depth = np.asarray(depth, dtype=float)
        s = np.zeros_like(depth)
        for m in range(200):
            a = (2 * m + 1) * math.pi
            s += 4 * self.p0 / a * np.sin(a * depth / (2 * self.H)) * self._ramp(a, T)
        return np.where(depth > 0, s, 0.0)

    def undissipated(self, T):
        """Mean pressure over the column / p0 (1 - U(T) for the step load)."""
        return sum(8 / ((2 * m + 1) * math.pi) ** 2 * self._ramp((2 * m + 1) * math.pi, T) for m in range(400))

    def settlement(self, T):
        """s = (H0 q(T) - H mean(p)) / M: skeleton strain of the measured M."""
        return (self.H0 * Q * self.load_fraction(T) - self.H * self.p0 * self.undissipated(T)) / self.M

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

    def errors(self, coupled_dir, targets=(0.05, 0.2, 0.5)):
        """For each target T, the dump closest to it: (T, max layer-mean pressure error / p0,
        settlement error / final settlement, numerical and exact settlement). Raises if no
        dump lies within 15% of a target."""
        steps = sorted(int(s) for s in self.t["Step"]
                       if s > self.step0 and os.path.exists(f"{coupled_dir}/prof.{int(s)}.txt"))
        s_final = self.H0 * Q / self.M
        out = []
        for Tt in targets:
            st = min(steps, key=lambda s: abs(self.T(s) - Tt))
            T = float(self.T(st))
            if abs(T - Tt) / Tt >= 0.15:
                raise ValueError(f"no dump near T = {Tt} (closest {T:.3f}); run longer")
            lm = self.layer_means(io.dump(f"{coupled_dir}/prof.{st}.txt"))
            err = max(abs(p - self.pressure([self.z_drain - z], T)[0]) / self.p0 for z, p in lm)
            row = list(self.t["Step"]).index(st)
            s_num = self.t[self.zc][0] - self.t[self.zc][row]
            s_exact = self.settlement(T)
            out.append((T, err, abs(s_num - s_exact) / s_final, s_num, s_exact))
        return out
