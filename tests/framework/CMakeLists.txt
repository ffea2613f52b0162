# tests for framework
