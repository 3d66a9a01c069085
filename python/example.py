import numpy as np
import modjscc

# One encoder's SDR, and the best encoder at the same setting (= `modjscc sdr|optimize --json`).
# (This one has E[A^2] = modjscc.power(0, 1.6, 2.2) = 1.011 > 1, hence its SDR above the optimum.)
print(modjscc.sdr(snr_db=10, px=1, pz=0.111111, alpha=0, beta=1.6, delta=2.2))
best = modjscc.optimize(snr_db=10, px=1, pz=0.111111)
print(best["alpha"], best["beta"], best["delta"], best["sdr"], best["status"])

# Arrays broadcast: the SDR over 5 SNRs x 2 SI correlations, in one call.
grid = modjscc.sdr(snr_db=np.arange(0, 21, 5), si_correlation=[[0.8], [0.9]],
                   alpha=0, beta=1.6, delta=2.2, normalize=True)
print(grid.shape, modjscc.to_db(grid).round(2))

# Per sample, at the paper's Fig. 3 setup: sensor, channel, exact MMSE decoder.
P, snr_db = 1.3, 6.0
pz = P * 0.19 / 0.81  # SI correlation 0.9
rng = np.random.default_rng(1)
x = np.sqrt(P) * rng.standard_normal(200_000)
y = x + np.sqrt(pz) * rng.standard_normal(x.size)
sensor = modjscc.ModuloSensor(0.75, -1.18, 3.2, "centroid")
controller = modjscc.ModuloController(0.75, -1.18, 3.2, snr_db, "centroid")
b = sensor.encode(x, p_enc=P) + rng.standard_normal(x.size) / np.sqrt(modjscc.from_db(snr_db))
xhat = controller.decode(b, y, prior_mean=0, prior_variance=P, pz=pz, p_enc=P)
exact = modjscc.sdr(snr_db=snr_db, px=P, pz=pz, alpha=0.75, beta=-1.18, delta=3.2,
                    representative="centroid")
print(f"SDR: empirical {P / np.mean((x - xhat) ** 2):.3f}, exact {exact:.3f}")

# Steady-state LQG costs at the Fig. 3 setup (= `modjscc bounds --json`).
bounds = modjscc.bounds(lambda_=2, sigma_w2=1, snr_db=6, q=5, r=1, si_correlation=0.9)
print(f"J >= {bounds['impossibility']:.3f} (Theorem 2), modulo {bounds['achievable']:.3f}, "
      f"linear {bounds['linear']['cost']:.3f}")
