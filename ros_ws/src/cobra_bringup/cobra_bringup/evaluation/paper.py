"""Numbers quoted from the paper (../shared/paper/snake_tactile_hrl.tex), for the report to set
beside ours. They are the authors' measurements on their hardware and model, not ours."""

# Table 3: real-time factor against the number of tactile sensors.
TABLE3_SENSORS = [0, 50, 100, 150, 200]
TABLE3_RTF = {"Gazebo": [2.28, 0.27, 0.09, 0.05, 0.02], "MuJoCo": [110.3, 31.79, 24.37, 19.92, 12.37],
              "Webots": [42.3, 2.31, 1.08, 0.69, 0.33], "PyBullet": [59.4, 49.8, 34.8, None, None]}
# Section 4 (from Table 1): the tactile Adaptors' return over DR's and over the best Mi's.
OURS_OVER_DR = {"T7": 1.29, "T8": 1.49}
OURS_OVER_BEST_MI = {"T7": 1.23, "T8": 2.33}
