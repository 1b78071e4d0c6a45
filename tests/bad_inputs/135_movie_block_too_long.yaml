# issue 27: the movies' share errors need two blocks within the movie
# expect: config key targets.movies.block_s: got 1000.0 s
# expect: allowed: from targets.movies.frame_interval_s = 0.25 s to half of tar
targets:
  movies: {block_s: 1000.0}
