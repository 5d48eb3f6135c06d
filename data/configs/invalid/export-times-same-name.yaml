# expect: two export times give the same file names (matrices-t1.0000-*.mtx)
# Mistake: two export times that differ below the 0.0001 s the file names print
# (matrices-t1.0000-M.mtx twice): the second set would overwrite the first.
model: ../../models/scole.yaml
environment:
  type: space
simulation:
  equations: first_order
  duration: 2.0
  export_matrices_at: [1.0, 1.00001]
