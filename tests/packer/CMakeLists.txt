# tests/packer: being written
