name: a
mass: &m 1.0
inertia: [*m, *m, *m]
