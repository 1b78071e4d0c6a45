rule render_movies:
    """Movies S4-S6 (H.264), their poster frames and what ffmpeg reads back (frames, duration), from
    the frames in the movies target's plot data (replicate.animation).  One job for the three: the
    drawing kernels load once, and each movie takes a few seconds."""
    input:
        plotdata="{root}/plotdata/movies.npz",
        metrics="{root}/metrics/movies.json",
        src=P.movie_src(),
    output:
        mp4=expand("{root}/movies/{movie}.mp4", movie=P.movies, allow_missing=True),
        poster=expand("{root}/movies/{movie}.png", movie=P.movies, allow_missing=True),
        meta=expand("{root}/movies/{movie}.json", movie=P.movies, allow_missing=True),
    log:
        "{root}/logs/movies/render.log",
    benchmark:
        "{root}/benchmarks/movies/render.tsv"
    wildcard_constraints:
        root=P.root_re,
    priority: 5  # ~20 s in one job: started as soon as its frames exist, not left for the end
    params:
        movies=P.movies,
        fps=lambda w: P.cfgs[w.root]["targets"]["movies"]["fps"],
    script:
        "../scripts/render_movie.py"
