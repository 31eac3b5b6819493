"""The paper's reference numbers (../shared/paper/jiang-ars-mixed-platoon.tex), as the README's tables
print them beside ours."""

PAPER_IDM = {"delay_per_vehicle_s": 57.98, "energy_per_vehicle_wh": 612.42 / 4}  # Table II, 1+3
# The paper's ARS rows, per vehicle (delay s, energy Wh): Table II gives the 1+3 platoon's total energy (÷ 4 here),
# Table III (tab:sen) per vehicle already, keyed by ω1/ω2.
# The paper's "ARS with DR" stands beside both readings of DR: the re-timed ER and energy plus distance.
PAPER_ARS_TABLE2 = {"episodic": (165.22, 104.81 / 4), "distributed": (239.78, 156.85 / 4),
                    "distributed_distance": (239.78, 156.85 / 4)}
PAPER_ARS_TABLE3 = {"1/1": (133.84, 59.30), "1/2": (103.24, 92.99), "1/3": (96.38, 79.54), "1/4": (77.04, 83.48),
                    "1/5": (61.04, 81.58), "1/6": (55.11, 70.98), "2/1": (164.64, 29.03), "3/1": (167.71, 31.55),
                    "4/1": (163.78, 29.84), "5/1": (163.41, 29.73), "6/1": (165.78, 26.79)}

# The paper's DRL columns of Table III (tab:sen), per vehicle (delay s, energy Wh), keyed by ω1/ω2.
PAPER_DRL_TABLE3 = {
    "ppo-dr": {"1/1": (116.24, 99.47), "1/2": (107.44, 126.26), "1/3": (78.71, 106.04), "1/4": (96.77, 124.78),
               "1/5": (124.84, 106.10), "1/6": (98.64, 88.01), "2/1": (72.78, 113.87), "3/1": (67.78, 95.69),
               "4/1": (90.91, 112.64), "5/1": (98.91, 102.88), "6/1": (154.18, 48.40)},
    "ddpg": {"1/1": (61.78, 89.78), "1/2": (162.51, 78.27), "1/3": (81.91, 106.77), "1/4": (81.98, 111.74),
             "1/5": (162.24, 77.70), "1/6": (161.71, 77.94), "2/1": (151.91, 77.81), "3/1": (79.64, 111.56),
             "4/1": (165.38, 77.79), "5/1": (159.24, 78.39), "6/1": (162.04, 69.68)},
}
