// CPU reference integrator (in progress).
