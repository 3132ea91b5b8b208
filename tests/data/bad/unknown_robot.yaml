name: typo
robot: anymall
