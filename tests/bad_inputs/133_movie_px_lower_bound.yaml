# a movie below 2 px per mm
# expect: config key targets.movies.px_per_mm: got 1
# expect: allowed: a number >= 2
targets:
  movies: {px_per_mm: 1}
