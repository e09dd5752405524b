# tests/quad: being written
