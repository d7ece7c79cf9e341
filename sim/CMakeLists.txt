# the virtual platform (sim/)
