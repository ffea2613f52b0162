# slung_hdf5: crash-safe HDF5 trajectory files and the logger system.
