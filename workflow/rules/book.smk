# The replication status (headlines and claims against their expectations) and the rendered book.
BOOK_SRC = "book"
BOOK_SOURCES = sorted(str(p) for p in Path(BOOK_SRC).rglob("*") if p.is_file())
BOOK_FILES = book_files(BOOK_SRC)  # the results files its values.yml and tables.yml name
BOOK_FIGURES = {  # scene: figures, as the figure rules name them
    "folded_chain": FOLDED_FIGURES,
    "peeling": PEELING_FIGURES,
    "admissibility": ADMISSIBILITY_FIGURES,
    "chain_validation": CHAIN_FIGURES,
    "folded_discrete": FOLDED_DISCRETE_FIGURES,
    "peers": ["peers"],
    "bubble": BUBBLE_FIGURES + WITHDRAWAL_FIGURES,
    "touchdown": VIBRATION_SWEEP_FIGURES,
    "lowering": LOWERING_THRESHOLD_FIGURES,
    "impact": ["impact"],
}
BOOK_ANIMATIONS = {"bubble": BUBBLE_ANIMATIONS, "folded_discrete": FOLDED_DISCRETE_ANIMATIONS}
BOOK_FIGURE_KEYS = [f"{scene}/{name}" for scene, names in BOOK_FIGURES.items() for name in names] + [
    f"{scene}/{name}" for scene, names in BOOK_ANIMATIONS.items() for name in names
]


rule status:
    input:
        files=[f"results/{name}" for name in STATUS_FILES],
        expected=EXPECTED,
        claims=CLAIMS,
        code=code("status"),
    output:
        json="results/status/status.json",
    params:
        names=STATUS_FILES,
        cfg=job("status"),
    log:
        "logs/book/status.log",
    script:
        "../scripts/status.py"


rule book:
    input:
        files=[f"results/{name}" for name in BOOK_FILES],
        characteristics="results/bubble/characteristics.json",
        figures=[png for scene, names in BOOK_FIGURES.items() for png in figures(scene, names).values()]
        + [gif for scene, names in BOOK_ANIMATIONS.items() for gif in animations(scene, names).values()],
        meta=[meta for scene, names in BOOK_FIGURES.items() for meta in figure_meta(scene, names)]
        + [meta for scene, names in BOOK_ANIMATIONS.items() for meta in figure_meta(scene, names)],
        sources=BOOK_SOURCES,
        code=code("book"),
    output:
        html="results/book/html/index.html",
        record="results/book/book.json",
    params:
        src=lambda w: BOOK_SRC,
        names=BOOK_FILES,
        figure_names=BOOK_FIGURE_KEYS,
        cfg=job("book"),
    log:
        "logs/book/book.log",
    benchmark:
        "results/benchmarks/snakemake/book.tsv"
    script:
        "../scripts/book.py"
