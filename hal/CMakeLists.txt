# hardware abstraction layer
