# bench: being written
