# YADE DEM-PFV (FlowEngine) side of bench/yade_terzaghi: the Terzaghi column of
# examples/terzaghi rebuilt in YADE. Run headless by run.sh:
#   yade -n -x -j1 yade_terzaghi.py OUT_JSON [key=value ...]
# Stages: (1) a random cloud of ~1600 spheres (0.9-1.1 mm) in a box of the PORE_SP column's
# section, compacted by the top wall to sigma0 = 100 kPa, preloaded to 130 kPa and back
# (as examples/terzaghi/prep.in); (2) drained oedometric modulus M: the same ramped step
# q = 20 kPa without fluid, from a saved state; (3) bulk permeability of the pack by a
# steady incompressible flow between base and top, and permeabilityFactor scaled until it
# equals the target k; (4) consolidation: top drained (p = 0), base and sides impermeable,
# compressible fluid of the same storage coefficient S_s as the PORE_SP column
# (fluidBulkModulus = n_pack / S_s), the same ramped load; profiles p(y) recorded at the
# time factors of YADE's own c_v = (k/mu) / (1/M + S_s).
# Written for this bench from the YADE 2023.02a reference (FlowEngine, TriaxialStressController
# attribute docs), after reading /usr/share/doc/yade/examples/FluidCouplingPFV/oedometer.py to
# learn the API. The column axis is y here (TriaxialStressController's vertical), z in PORE_SP.
import json
import math
import sys
import time

from yade import pack

args = dict(a.split("=", 1) for a in sys.argv[2:])
OUT = sys.argv[1]
N = int(args.get("num", 1480))           # spheres (H as the PORE_SP column's 19.1 mm)
LX = float(args.get("lx", 0.0085))       # section side [m] (PORE_SP: 8.5 mm periodic)
YOUNG = float(args.get("young", 1.5e7))  # linear contact stiffness kn = E r (Hertz in PORE_SP)
S0, Q = 1e5, float(args.get("q", 2e4))   # preload stress, load step [Pa]
K_TARGET = float(args.get("perm", 3e-12))  # bulk permeability to calibrate to [m^2]
MU = 1e-3                                # viscosity [Pa s]
SS = float(args.get("Ss", 5e-7))         # storage coefficient n0/Kf of the PORE_SP column [1/Pa];
                                         # 0: incompressible (YADE's default, the water limit)
T_RAMP = float(args.get("tramp", 1e-3))  # load ramp [s] (PORE_SP: 500 steps of 2e-6 s)
TARGETS = [float(x) for x in args.get("targets", "0.05,0.2,0.5").split(",")]
T_END = float(args.get("tend", 0.55))    # run to this time factor
SEED = int(args.get("seed", 1))
res = {"mesh": int(args.get("mesh", 1000)), "num": N, "young": YOUNG, "q": Q, "k_target": K_TARGET, "mu": MU, "Ss": SS,
       "t_ramp": T_RAMP, "targets": TARGETS, "yade_version": version}
tic0 = time.time()

O.materials.append(FrictMat(young=YOUNG, poisson=0.25, frictionAngle=math.atan(0.5), density=2600, label="grains"))
O.materials.append(FrictMat(young=YOUNG, poisson=0.25, frictionAngle=0.0, density=0, label="walls"))
lo, hi = Vector3(0, 0, 0), Vector3(LX, float(args.get("ly0", 0.045)), LX)
O.bodies.append(aabbWalls([lo, hi], thickness=0, material="walls"))  # ids 0-5: x-, x+, y-, y+, z-, z+
cloud = pack.SpherePack()
placed = cloud.makeCloud(lo, hi, 0.5e-3, 0.1, N, False, seed=SEED)
cloud.toSimulation(material="grains")
grains = [b for b in O.bodies if isinstance(b.shape, Sphere)]
res["placed"] = len(grains)
v_solid = sum(4.0 / 3.0 * math.pi * b.shape.radius ** 3 for b in grains)

triax = TriaxialStressController(thickness=0, stressMask=2, internalCompaction=False,
                                 goal1=0, goal2=-S0, goal3=0, max_vel=1.0, label="triax")
newton = NewtonIntegrator(damping=0.4, label="newton")
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()],
                    [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]),
    FlowEngine(dead=1, label="flow"),
    GlobalStiffnessTimeStepper(active=1, timeStepUpdateInterval=100, timestepSafetyCoefficient=0.8),
    triax,
    PyRunner(iterPeriod=5, command="load_step()", label="loader", dead=True),
    PyRunner(iterPeriod=20, command="record()", label="recorder", dead=True),
    newton,
]
TOP, BASE = 3, 2  # wall ids (y+ and y-)


def height():
    return O.bodies[TOP].state.pos[1] - O.bodies[BASE].state.pos[1]


def settle(goal, tol=0.002, chunk=1000, maxit=60):
    triax.goal2 = -goal
    for _ in range(maxit):
        O.run(chunk, True)
        if unbalancedForce() < tol and abs(-triax.stress(TOP)[1] - goal) / goal < tol:
            return True
    return False


# (1) compaction and preload cycle, drained
tic = time.time()
res["compacted"] = settle(S0, tol=0.005)
triax.wall_bottom_activated = False  # from here on a fixed base, as PORE_SP's
newton.damping = 0.2
triax.max_vel = 0.05
res["preloaded"] = settle(S0 + 3e4)
res["unloaded"] = settle(S0)
res["t_prep"] = time.time() - tic
O.dynDt = False
res["dt_gst"] = O.dt  # the step GlobalStiffnessTimeStepper chose
if "dt" in args:  # a smaller fixed step (the incompressible fluid's coupling needs one)
    O.dt = float(args["dt"])
res["dt"] = O.dt
res["H0"] = height()
res["n_pack"] = 1.0 - v_solid / (LX * LX * height())
print("prep: H = %.3f mm, n = %.4f, dt = %.3g s, %.1f s" % (res["H0"] * 1e3, res["n_pack"], O.dt, res["t_prep"]))

# ramped load sigma0 -> sigma0 + q (the same shape as load.in's), on the loader PyRunner
ramp = {"t0": 0.0}


def load_step():
    f = min(1.0, (O.time - ramp["t0"]) / T_RAMP)
    triax.goal2 = -(S0 + Q * f)


O.saveTmp("prepared")

# (2) drained modulus: the same step without fluid, 0.02 s (PORE_SP: 10000 steps of 2e-6 s)
tic = time.time()
y0 = height()
ramp["t0"] = O.time
loader.dead = False
O.run(int(float(args.get("t_drained", 0.02)) / O.dt), True)
res["M"] = Q / ((y0 - height()) / y0)
res["t_drained"] = time.time() - tic
print("drained: M = %.4e Pa (%.1f s)" % (res["M"], res["t_drained"]))
O.loadTmp("prepared")
triax = [e for e in O.engines if e.label == "triax"][0]
flow = [e for e in O.engines if e.label == "flow"][0]
loader = [e for e in O.engines if e.label == "loader"][0]
recorder = [e for e in O.engines if e.label == "recorder"][0]
O.dt = res["dt"]
O.dynDt = False

# (3) bulk permeability, incompressible steady flow base -> top at dp = 1 Pa
tic = time.time()
flow.dead = 0
flow.useSolver = 3
flow.viscosity = MU
flow.boundaryUseMaxMin = [0, 0, 0, 0, 0, 0]
flow.meshUpdateInterval = int(args.get("mesh", 1000))  # YADE's default
flow.defTolerance = float(args.get("deftol", 0.3))
flow.fluidBulkModulus = 0.0
flow.permeabilityFactor = 1.0
A = LX * LX


def measure_k(dp=1e3):
    """Steady incompressible flow base -> top at dp with every body held still (the
    servo's wall motion would otherwise add its own flux), 2 steps (the new mesh is
    used from the second): k = Q mu H / (A dp); the motion is restored afterwards."""
    triax.dead = True
    saved = [(b.state.blockedDOFs, Vector3(b.state.vel), Vector3(b.state.angVel)) for b in O.bodies]
    for b in O.bodies:
        b.state.blockedDOFs = "xyzXYZ"
        b.state.vel = Vector3(0, 0, 0)
        b.state.angVel = Vector3(0, 0, 0)
    flow.bndCondIsPressure = [0, 0, 1, 1, 0, 0]
    flow.bndCondValue = [0, 0, dp, 0, 0, 0]
    flow.updateTriangulation = True
    O.run(2, True)
    qin, qout = flow.getBoundaryFlux(BASE), flow.getBoundaryFlux(TOP)
    for b, (dofs, v, w) in zip(O.bodies, saved):
        b.state.blockedDOFs, b.state.vel, b.state.angVel = dofs, v, w
    triax.dead = False
    return abs(qin) * MU * height() / (A * dp), qin, qout


k1, qin, qout = measure_k()
flow.permeabilityFactor = K_TARGET / k1
k2, qin2, qout2 = measure_k()
res.update({"k_factor1": k1, "permeabilityFactor": flow.permeabilityFactor, "k": k2,
            "flux_balance": abs(qin2 + qout2) / abs(qin2), "t_perm": time.time() - tic,
            "porosity_flow": flow.porosity})
print("permeability: factor 1 -> k = %.4e; factor %.4g -> k = %.4e m^2 (flux balance %.1e)"
      % (k1, flow.permeabilityFactor, k2, res["flux_balance"]))

# (4) consolidation
# YADE's storage is V_void / fluidBulkModulus per pore cell (backward Euler in the linear
# system), so S_s = flow.porosity / K_f with flow.porosity the void fraction of its mesh
# (0.40 here, below the box's 0.43: the mesh's volumes near the walls): K_f = porosity / S_s.
# The undrained plateau checks it (p at the base before drainage reaches it, within 1% of p0).
n = 1.0 - v_solid / (A * height())
Kf = flow.porosity / SS if SS > 0 else 0.0
H = height()
M = res["M"]
cv = (res["k"] / MU) / (1.0 / M + SS)
p0 = Q * (1.0 / M) / (1.0 / M + SS)
res.update({"Kf_yade": Kf, "n_load": n, "H": H, "cv": cv, "p0": p0})
flow.bndCondIsPressure = [0, 0, 0, 1, 0, 0]
flow.bndCondValue = [0, 0, 0, 0, 0, 0]
flow.fluidBulkModulus = Kf
flow.pZero = 0.0
flow.updateTriangulation = True
hist = {"t": [], "H": [], "s_top": [], "p_mean": []}
profiles = []
pending = [tt * H * H / cv for tt in TARGETS]


def cell_profile():
    """(height above the base, pressure) of every cell (Voronoi centre of the tetrahedron)."""
    ys, ps = [], []
    y_base = O.bodies[BASE].state.pos[1]
    for i in range(flow.nCells()):
        ys.append(flow.getCellCenter(i)[1] - y_base)
        ps.append(flow.getCellPressure(i))
    return ys, ps


def record():
    t = O.time - ramp["t0"]
    hist["t"].append(t)
    hist["H"].append(height())
    hist["s_top"].append(-triax.stress(TOP)[1])
    if pending and t >= pending[0]:
        pending.pop(0)
        ys, ps = cell_profile()
        profiles.append({"t": t, "H": height(), "y": ys, "p": ps})


ramp["t0"] = O.time
loader.dead = False
recorder.dead = False
O.timingEnabled = True
nsteps = int(T_END * H * H / cv / O.dt) + 1
tic, cpu = time.time(), time.process_time()
O.run(nsteps, True)
res["t_consolidation"] = time.time() - tic
res["cpu_consolidation"] = time.process_time() - cpu
res["steps_consolidation"] = nsteps
res["t_flow_engine"] = flow.execTime * 1e-9
res["engine_times"] = {(e.label or e.__class__.__name__): e.execTime * 1e-9 for e in O.engines}
res["ncells"] = flow.nCells()
res["hist"] = hist
res["profiles"] = profiles
res["t_script"] = time.time() - tic0
print("consolidation: %d steps, %.1f s (FlowEngine %.1f s), cv = %.4e, p0 = %.1f Pa"
      % (nsteps, res["t_consolidation"], res["t_flow_engine"], cv, p0))
with open(OUT, "w") as fh:
    json.dump(res, fh)
