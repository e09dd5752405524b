# tests/format: being written
