"""The paper's Tables I and II (100 scenes, 30 s per planner call), as printed there.

Each value is (mean, sd) or a rate in percent; None where the paper gives no figure.
"""

TABLE_I = [  # sensing variants, all with OR-MCTS
    ("mas/or_mcts", "MAS (IAS + SAS + FAS)", {"sr": 95, "time": (10.20, 9.71), "views": (3.71, 0.93), "attempts": (1.41, 0.69)}),
    ("ias_fas/or_mcts", "IAS + FAS", {"sr": 92, "time": (9.71, 9.57), "views": (3.74, 1.07), "attempts": (3.97, 1.89)}),
    ("ias_sas/or_mcts", "IAS + SAS", {"sr": 61, "time": (18.08, 12.74), "views": (3.29, 0.86), "attempts": (1.00, 0.00)}),
    ("dias/or_mcts", "DIAS", {"sr": 27, "time": (24.25, 11.51), "views": (4.42, 1.76), "attempts": (1.00, 0.00)}),
    ("ias/or_mcts", "IAS", {"sr": 4, "time": (38.75, 24.08), "views": (1.26, 0.52), "attempts": (1.00, 0.00)}),
]

TABLE_II = [  # planners, all with MAS
    ("mas/or_mcts", "OR-MCTS", {"sr": 95, "time": (10.20, 9.71), "attempts": (1.41, 0.69), "moved": (3.83, 0.95),
                                "distance": (57.55, 22.61)}),
    ("mas/ss_mcts", "SS-MCTS", {"sr": 78, "time": (14.90, 10.89), "attempts": (1.66, 0.96), "moved": (3.46, 0.65),
                                "distance": (44.78, 16.41)}),
    ("mas/tsad", "TSAD", {"sr": 79, "time": (14.54, 10.94), "attempts": (1.56, 1.10), "moved": (4.61, 2.66),
                          "distance": (137.71, 88.99)}),
    ("mas/wtl", "WTL", {"sr": 59, "time": (18.58, 11.84), "attempts": (2.02, 1.32), "moved": (3.41, 0.76),
                        "distance": (152.22, 47.55)}),
]

# Every method of the two tables, in order, once each (mas/or_mcts is in both), then the oracle.
DEFAULT_METHODS = [m for m, _, _ in TABLE_I] + [m for m, _, _ in TABLE_II if m != "mas/or_mcts"] + ["oracle"]
