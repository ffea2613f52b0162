# slung_control
