# tests/runtime: being written
