# tests for estimation
