# issue 39, item 3: an override that contradicts the named protocol was dropped without a word
# expect: scenario 'converged': the overrides set model.dt_s = 0.01
# expect: which its protocol protocols/converged.yaml sets to 0.00125
scenario: converged
model:
  dt_s: 0.01
