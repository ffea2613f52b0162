# tests for plant
