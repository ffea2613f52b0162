# slung_experiments
