# packer: being written
