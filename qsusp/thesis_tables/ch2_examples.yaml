# Section 2.4: example solutions, transcribed from the thesis text.
# Limited-state gains are in the optimiser's convention u = -K g, g = M x (eq 2.16), without the
# zero first element the thesis prints for the forms of eq 2.30.
full_state:                 # section 2.4.1, u = +k . (x1 - x0, x2 - x0, x1', x2')
  gains: [30118, -18303, 1204, -3170]
initial:                    # section 2.4.2, the initial estimate with M of eq 2.30
  K: [-30000, -1000, 3000]
  eigenvalues: [[-4.722, 8.967], [-4.722, -8.967], [-11.28, 51.74], [-11.28, -51.74]]
  J: 27588
  grad: [-0.19404, -0.38616, -1.7744]
limited_state:
  relative_displacement:    # M of eq 2.30: x1 - x2, x1', x2'
    start: [-30000, -1000, 3000]
    improved: [-29865, -1035, 4243]
    printed: [-29820, -1008, 4457]
  relative:                 # x1 - x2 and x1' - x2' only ("following the same sequence": same start)
    start: [-30000, -1000]
    printed: [-3785, -1320]
  separate:                 # x1, x2, x1', x2' with Hac's road, alpha = 0.005
    start: [-30000, 30000, -1000, 3000]
    printed: [-29293, 30530, -998, 4487]
