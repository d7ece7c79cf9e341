# sources of firmware/control
