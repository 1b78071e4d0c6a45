# a movie at 0 fps
# expect: config key targets.movies.fps: got 0
# expect: allowed: a number > 0
targets:
  movies: {fps: 0}
