name: x
formulation: srbd_phasee
robot: monoped
