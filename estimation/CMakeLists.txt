# slung_estimation
