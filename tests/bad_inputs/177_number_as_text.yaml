# issue 52: a number arriving as text got the exponent's hint ("write it with a decimal point")
# expect: config key analysis.d_c_mm: got '2.5'
# expect: arrived as text
analysis: {d_c_mm: "2.5"}
