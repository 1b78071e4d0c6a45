rule render_movie:
    """Movie S4, S5 or S6 (H.264) and its poster frame, from the frames in the movies target's plot
    data (replicate.animation); the JSON beside it holds what ffmpeg reads back (frames, duration)."""
    input:
        plotdata="results/plotdata/movies.npz",
        metrics="results/metrics/movies.json",
        src=MOVIE_SRC,
    output:
        mp4="results/movies/{movie}.mp4",
        poster="results/movies/{movie}.png",
        meta="results/movies/{movie}.json",
    log:
        "results/logs/movies/{movie}.log",
    benchmark:
        "results/benchmarks/movies/{movie}.tsv"
    wildcard_constraints:
        movie="|".join(MOVIES),
    params:
        fps=CFG["targets"]["movies"]["fps"],
    script:
        "../scripts/render_movie.py"
