# The paper's simulation example (Section Simulation, after Chen & Patton):
# x' = A x + B u + D v, y = C x; x2 is not measured.
A: [[-1, 1, 0], [-1, 0, 0], [0, -1, -1]]
B: [[0], [0], [1]]
C: [[1, 0, 0], [0, 0, 1]]
D: [[-1], [0], [0]]
uio:
  Y: [[1, 1], [1, 1], [1, 1]]
  gain: {method: lqr, Q: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], R: [[1, 0], [0, 1]]}
