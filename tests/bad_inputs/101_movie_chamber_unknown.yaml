# issue 27, item 5 (found by tests/test_config_properties.py): a movie in an undeclared chamber was a KeyError at parse time
# expect: config key targets.movies.movies.S4.chamber: got 'nowhere'
# expect: allowed: a chamber declared under chambers: ['circle20', 'lshape40',
targets:
  movies: {movies: {S4: {chamber: nowhere, Pe: 9.5}}}
