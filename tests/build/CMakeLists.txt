# tests/build: being written
