# Sources of the solve module (IPOPT backend).
