# sources of firmware/model
