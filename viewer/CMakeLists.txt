# viewer: being written
