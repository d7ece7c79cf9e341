# sources of firmware/memory
