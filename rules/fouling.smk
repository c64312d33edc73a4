# The fouling study (thesis 3.1; liggghts_inputs/studies/fouling.py plans its runs, postprocess/fouling.py
# classifies them): micron bronze incidents on a poured powdery bronze bed.
#   results/fouling/{fvariant}/beds/{fbed}/run/run.json, summary.json      the settled bed (the run
#       of the first variant that settles it the same: Study.bed_run)
#   results/fouling/{fvariant}/impacts/{fbed}/{batch}/v{v}/k{k}/run/run.json   one impact
#   results/fouling/{fvariant}/impacts/{fbed}/{batch}/v{v}/k{k}/summary.json   its classification
#   results/fouling/{fvariant}/outcomes.csv                                 every impact of the map
#   results/tables/fouling_*.csv, results/figures/fouling_*.png            the regime maps
# {fvariant} is `main` (config fouling) or a name of fouling.variants; {fbed} a name of fouling.beds.
from liggghts_inputs.studies import fouling, mechanisms

fouling_analysis = LazyModule("postprocess.fouling")  # (scipy: imported by the jobs that classify)
fouling_figures = LazyModule("postprocess.fouling_figures")

# bad input in the fouling section (material, batch, speed, ensemble, bed width) stops here
FOULING = fouling.Study(config, where=config_part("fouling", workflow.overwrite_configfiles))


def fouling_study(wildcards):
    return FOULING.variant_study(wildcards.fvariant)


def fouling_ranks(wildcards):
    return fouling_study(wildcards).ranks(wildcards.fbed)


def fouling_launcher(wildcards):
    return config["mpi"]["launcher"] if fouling_ranks(wildcards) > 1 else ""


def fouling_settling_definition(wildcards):
    st = fouling_study(wildcards).settling(wildcards.fbed)
    return json.dumps({"parameters": st.parameters(), "ranks": fouling_ranks(wildcards)}, sort_keys=True)


def fouling_impact_plan(wildcards):
    return fouling_study(wildcards).impact(wildcards.batch, wildcards.v, wildcards.k, name=wildcards.fbed)


def fouling_impact_definition(wildcards):
    return json.dumps(
        {"parameters": fouling_impact_plan(wildcards).parameters(), "ranks": fouling_ranks(wildcards)}, sort_keys=True
    )


def fouling_outcome_inputs(wildcards):
    return fouling_study(wildcards).impacts()


MECHANISMS = FOULING.f["mechanisms"]


# the variants table: every variant but the entries of the studies of their own (mechanisms, history)
def fouling_variants_outcomes(wildcards):
    return {v: f"results/fouling/{v}/outcomes.csv" for v in FOULING.table_variants()}


rule fouling_bed_run:
    input:
        engine=ENGINE,
        sources=RUN_STAMP,
    output:
        record="results/fouling/{fvariant}/beds/{fbed}/run/run.json",
    log:
        "logs/fouling/{fvariant}/beds/{fbed}.run.log",
    threads: fouling_ranks
    resources:
        mpi=fouling_launcher,
        tasks=fouling_ranks,
        cpus_per_task=1,
    params:
        definition=digested(fouling_settling_definition),
    run:
        st = fouling_study(wildcards).settling(wildcards.fbed)
        log_path = job_log(
            log[0],
            f"fouling {wildcards.fvariant}: pouring and settling {wildcards.fbed} "
            f"({st.bed.label}) on {resources.tasks} rank(s)",
        )
        simulate_settling(
            st, Path(output.record).parent, ranks=int(resources.tasks), launcher=resources.mpi, job_log=log_path
        )


def fouling_bed_run(wildcards):
    return FOULING.bed_run(wildcards.fvariant, wildcards.fbed)


rule fouling_bed:
    input:
        record=fouling_bed_run,
        sources=SUMMARY_STAMP,
    output:
        summary="results/fouling/{fvariant}/beds/{fbed}/summary.json",
    log:
        "logs/fouling/{fvariant}/beds/{fbed}.log",
    localrule: True
    run:
        st = fouling_study(wildcards).settling(wildcards.fbed)
        s = summarise_settling(st, Path(input.record).parent, dest=Path(output.summary).parent)
        fouling_analysis.add_connectivity(
            Path(output.summary), st.bed.period(), st.bed.d, run_dir=Path(input.record).parent
        )
        s = fouling_analysis.add_history(Path(output.summary), st, run_dir=Path(input.record).parent)
        job_log(
            log[0],
            f"kinetic energy {s['kinetic_energy_J']} J, {s['contacts']} contacts, "
            f"{s['yielded_contacts']} yielded, {s['connected_fraction']:.3f} of the particles "
            f"on the plate's cluster, solid fraction {s['solid_fraction']:.3f}, "
            f"{(s.get('history') or {}).get('yielded_share')} of the contacts yielded, valid: {s['valid']}",
        )


# The impacts of one speed of a batch (every member k of its ensemble) are one engine job and one
# analysis job: a job per impact would make the full study thousands of jobs, and Snakemake's own
# scheduling of them, not the engine, the larger part of its time. Every impact keeps its own run
# directory and summary; asking for one member's summary runs its speed's ensemble.
def fouling_members(variant):
    return list(FOULING.variant_study(variant).members())


def fouling_member(wildcards, k):
    return Wildcards(fvariant=wildcards.fvariant, fbed=wildcards.fbed, batch=wildcards.batch, v=wildcards.v, k=str(k))


def fouling_ensemble_definition(wildcards):
    return json.dumps(
        {
            "parameters": [
                fouling_impact_plan(fouling_member(wildcards, k)).parameters()
                for k in fouling_members(wildcards.fvariant)
            ],
            "ranks": fouling_ranks(wildcards),
        },
        sort_keys=True,
    )


# one rule for every variant of the same members (a rule per variant would be many rules that
# Snakemake matches every target against)
_fouling_groups = {}
for _fv in FOULING.variants:
    _fouling_groups.setdefault(tuple(fouling_members(_fv)), []).append(_fv)
for _i, (_members, _fvs) in enumerate(_fouling_groups.items()):

    rule:
        name:
            f"fouling_impacts_run__{len(_members)}_{_i}"
        input:
            engine=ENGINE,
            sources=RUN_STAMP,
            bed=fouling_bed_run,
        output:
            records=[
                f"results/fouling/{{fvariant}}/impacts/{{fbed}}/{{batch}}/v{{v}}/k{k}/run/run.json" for k in _members
            ],
        log:
            "logs/fouling/{fvariant}/impacts/{fbed}/{batch}/v{v}.run.log",
        wildcard_constraints:
            fvariant="|".join(re.escape(v) for v in _fvs),
        threads: fouling_ranks
        resources:
            mpi=fouling_launcher,
            tasks=fouling_ranks,
            cpus_per_task=1,
        params:
            definition=digested(fouling_ensemble_definition),
        run:
            log_path = job_log(
                log[0],
                f"fouling ensemble {dict(wildcards)}: {len(output.records)} impacts on "
                f"{resources.tasks} rank(s)",
            )
            for k, record in enumerate(output.records, start=1):
                simulate_impact(
                    fouling_impact_plan(fouling_member(wildcards, k)),
                    Path(input.bed).parent,
                    Path(record).parent,
                    ranks=int(resources.tasks),
                    launcher=resources.mpi,
                    job_log=log_path,
                )

    rule:
        name:
            f"fouling_impacts__{len(_members)}_{_i}"
        input:
            records=[
                f"results/fouling/{{fvariant}}/impacts/{{fbed}}/{{batch}}/v{{v}}/k{k}/run/run.json" for k in _members
            ],
            bed="results/fouling/{fvariant}/beds/{fbed}/summary.json",
            sources=[SUMMARY_STAMP, str(Path(workflow.basedir, "postprocess", "fouling.py"))],
        output:
            summaries=[
                f"results/fouling/{{fvariant}}/impacts/{{fbed}}/{{batch}}/v{{v}}/k{k}/summary.json" for k in _members
            ],
        log:
            "logs/fouling/{fvariant}/impacts/{fbed}/{batch}/v{v}.log",
        wildcard_constraints:
            fvariant="|".join(re.escape(v) for v in _fvs),
        localrule: True
        run:
            study = fouling_study(wildcards)
            lines = []
            for k, record in enumerate(input.records, start=1):
                s = fouling_analysis.summarise(
                    fouling_impact_plan(fouling_member(wildcards, k)),
                    Path(record).parent,
                    rise=study.f["classify"]["rise"],
                    reach=study.classify_reach,
                )
                lines.append(f"k{k}: {s['outcome']}, {s['removed']} removed, {s['steps']} steps")
            job_log(log[0], "; ".join(lines))


rule fouling_outcomes:
    input:
        fouling_outcome_inputs,
    output:
        csv="results/fouling/{fvariant}/outcomes.csv",
    log:
        "logs/fouling/{fvariant}/outcomes.log",
    localrule: True
    run:
        df = fouling_analysis.collect(input)
        Path(output.csv).parent.mkdir(parents=True, exist_ok=True)
        df.to_csv(output.csv, index=False)
        job_log(log[0], f"{len(df)} impacts")


def fouling_calibration_outcomes(wildcards):
    return {v: f"results/fouling/{v}/outcomes.csv" for v in config["fouling"]["calibration"]["variants"]}


def fouling_sintered_outcomes(wildcards):
    return {v: f"results/fouling/{v}/outcomes.csv" for v in FOULING.f["sintered_figure"]["variants"]}


# The fouling study's tables and figures: one rule each, each from the ensembles it needs (the main
# map's from results/fouling/main/ alone); rules/scripts/fouling.py draws them.
rule fouling_regimes:
    input:
        main="results/fouling/main/outcomes.csv",
    output:
        csv="results/tables/fouling_regimes.csv",
        png=report("results/figures/fouling_regimes.png", caption="report/fouling.rst", category="Fouling layer"),
    log:
        "logs/figures/fouling_regimes.log",
    localrule: True
    script:
        "scripts/fouling.py"


rule fouling_ranges:
    input:
        main="results/fouling/main/outcomes.csv",
    output:
        csv="results/tables/fouling_ranges.csv",
        png=report("results/figures/fouling_overview.png", caption="report/fouling.rst", category="Fouling layer"),
    log:
        "logs/figures/fouling_ranges.log",
    localrule: True
    script:
        "scripts/fouling.py"


# the classification's own uncertainty (postprocess/fouling.py bounce_sensitivity): the main map's bounce
# counts under other rise thresholds and a camera-like criterion, from its summaries
rule fouling_classification:
    input:
        summaries=lambda w: FOULING.impacts(),
    output:
        csv="results/tables/fouling_classification.csv",
    log:
        "logs/figures/fouling_classification.log",
    localrule: True
    params:
        d_bed=FOULING.bed().d,
    run:
        table = fouling_analysis.bounce_sensitivity(input.summaries, params.d_bed)
        Path(output.csv).parent.mkdir(parents=True, exist_ok=True)
        table.to_csv(output.csv, index=False)
        job_log(log[0], f"{len(table)} rows")


rule fouling_removal_energy:
    input:
        main="results/fouling/main/outcomes.csv",
    output:
        csv="results/tables/fouling_removal_energy.csv",
    log:
        "logs/figures/fouling_removal_energy.log",
    localrule: True
    script:
        "scripts/fouling.py"


rule fouling_variants:
    input:
        unpack(fouling_variants_outcomes),
    output:
        csv="results/tables/fouling_variants.csv",
    log:
        "logs/figures/fouling_variants.log",
    localrule: True
    script:
        "scripts/fouling.py"


rule fouling_calibration:
    input:
        unpack(fouling_calibration_outcomes),
    output:
        csv="results/tables/fouling_calibration.csv",
    log:
        "logs/figures/fouling_calibration.log",
    localrule: True
    params:
        gammas={v: FOULING.variant_study(v).material.gamma for v in config["fouling"]["calibration"]["variants"]},
        calibration={k: v for k, v in config["fouling"]["calibration"].items() if k != "variants"},
        gamma=FOULING.material.gamma,
    script:
        "scripts/fouling.py"


rule fouling_sintered:
    input:
        unpack(fouling_sintered_outcomes),
    output:
        csv="results/tables/fouling_sintered.csv",
        png=report(
            "results/figures/fouling_sintered.png", caption="report/fouling_sintered.rst", category="Fouling layer"
        ),
    log:
        "logs/figures/fouling_sintered.log",
    localrule: True
    params:
        sintered={v: FOULING.f["variants"][v].get("label", v) for v in FOULING.f["sintered_figure"]["variants"]},
    script:
        "scripts/fouling.py"


# the single contact (liggghts_inputs/runs/single_contact.py): one incident of each batch on the plate and
# on one bed particle, each law, the sticking velocity by bisection of engine collisions and e(v)
from liggghts_inputs.runs import single_contact

SINGLE_CONTACT = MECHANISMS.get("single_contact") or {}
SINGLE_CONTACT_LAWS = tuple(SINGLE_CONTACT.get("laws") or single_contact.LAWS_COMPARED)
SINGLE_CONTACT_REL = SINGLE_CONTACT.get("rel", single_contact.REL)
SINGLE_CONTACT_POINTS = SINGLE_CONTACT.get("grid_points", single_contact.GRID_POINTS)


def single_contact_targets():
    batches = SINGLE_CONTACT.get("batches") or list(FOULING.batches)
    for b in batches:
        FOULING.batch(b)  # an unknown batch stops here, naming the batches defined
    return [
        f"results/fouling/single_contact/{law}/{b}-{c}/summary.json"
        for law in SINGLE_CONTACT_LAWS
        for b in batches
        for c in single_contact.CONTACTS
    ]


def single_contact_pair(wildcards):
    return single_contact.pair(FOULING, wildcards.batch, wildcards.contact, wildcards.law)


def single_contact_definition(wildcards):
    p = single_contact_pair(wildcards)
    return json.dumps(
        {
            "pair": p.label,
            "materials": [p.a.as_dict(), p.b.as_dict()],
            "v_max": max(FOULING.speeds),
            "rel": SINGLE_CONTACT_REL,
            "grid_points": SINGLE_CONTACT_POINTS,
        },
        sort_keys=True,
    )


rule fouling_single_contact_run:
    input:
        engine=ENGINE,
        sources=[RUN_STAMP, SUMMARY_STAMP, str(Path(workflow.basedir, "liggghts_inputs", "runs", "single_contact.py"))],
    output:
        summary="results/fouling/single_contact/{law}/{batch}-{contact}/summary.json",
    log:
        "logs/fouling/single_contact/{law}/{batch}-{contact}.log",
    wildcard_constraints:
        law="|".join(SINGLE_CONTACT_LAWS),
        contact="|".join(single_contact.CONTACTS),
    params:
        definition=digested(single_contact_definition),
    run:
        s = single_contact.locate(
            wildcards.law,
            single_contact_pair(wildcards),
            wildcards.contact,
            Path(output.summary).parent,
            max(FOULING.speeds),
            lambda col, d: simulate_collision(col, d, job_log=Path(log[0])),
            summarise_collision,
            rel=SINGLE_CONTACT_REL,
            points=SINGLE_CONTACT_POINTS,
        )
        s["batch"] = wildcards.batch
        write_json(output.summary, s)
        job_log(
            log[0],
            f"v_s engine {s['sticking_velocity_engine_mps'] or s['sticking_velocity_engine_not_found']} m/s, "
            f"ODE {s['sticking_velocity_ode_mps']:.4g} m/s, {len(s['runs'])} engine runs",
        )


rule fouling_single_contact:
    input:
        single_contact_targets(),
    output:
        csv="results/tables/fouling_single_contact.csv",
        png=report(
            "results/figures/fouling_single_contact.png",
            caption="report/fouling_single_contact.rst",
            category="Fouling layer",
        ),
    log:
        "logs/figures/fouling_single_contact.log",
    localrule: True
    script:
        "scripts/fouling.py"


def fouling_mechanism_outcomes(wildcards):
    return mechanisms.outcomes(FOULING)


# the mechanism study of the powdery bed (`make mechanisms`; docs/fouling.md)
rule fouling_mechanisms:
    input:
        unpack(fouling_mechanism_outcomes),
    output:
        csv="results/tables/fouling_mechanisms.csv",
        png=report(
            "results/figures/fouling_mechanisms.png", caption="report/fouling_mechanisms.rst", category="Fouling layer"
        ),
    log:
        "logs/figures/fouling_mechanisms.log",
    localrule: True
    params:
        labels=mechanisms.labels(FOULING),
        sintered=MECHANISMS.get("sintered", []),
        speeds=mechanisms.speeds(FOULING),
    script:
        "scripts/fouling.py"


rule fouling_picture:
    input:
        csv="results/fouling/main/outcomes.csv",
    output:
        png=report(
            "results/figures/fouling_removal.png", caption="report/fouling_removal.rst", category="Fouling layer"
        ),
    log:
        "logs/figures/fouling_removal.log",
    localrule: True
    params:
        batch=config["fouling"]["picture"]["batch"],
        bed=config["fouling"]["bed"],
    run:
        import pandas as pd

        chosen = fouling_analysis.choose_removal(pd.read_csv(input.csv), params.batch)
        if chosen is None:
            raise ValueError(
                f"no impact of batch {params.batch} removed a particle: nothing to draw "
                "(config fouling.picture.batch)"
            )
        v, k = chosen
        base = Path(fouling.impact_path("main", params.bed, params.batch, v, k)).parent
        s = json.loads((base / "summary.json").read_text())
        with DRAWING:
            fouling_figures.render_removal(
                base / "run",
                s["removed_ids"],
                output.png,
                title=f"{s['incident_diameter_m'] * 1e6:.0f} um at {v:g} m/s: "
                f"{s['removed']} particles removed (red), {s['outcome']}",
            )
        job_log(log[0], f"drew {base}")


# The thresholds located (postprocess/fouling_edges.py): step 0 brackets each edge between two speeds
# of the variant's map; every later step (a checkpoint: its next speeds are the previous step's
# result) runs the ensembles at the brackets' middles through the map's own ensemble rules, which take
# any speed, and keeps the half of each bracket that holds its edge. Every edge of a variant (its
# batches times the configured kinds) moves in the same step, one checkpoint for all of them: each
# checkpoint's outputs make Snakemake rebuild the jobs behind it, a dry run too, so one per edge and
# step (27 for the main map: 9 edges, steps 0-2) cost seconds for every `snakemake` call on a full tree.
#   results/fouling/{fvariant}/edges/step{n}.json   {"variant", "step", "edges": {"batch/edge": state}}
fouling_edges = LazyModule("postprocess.fouling_edges")

EDGES = FOULING.f["edges"]


def edge_keys(variant):
    """The key "batch/edge" of every edge of ``variant``, in the order of its table's rows."""
    return [f"{b}/{e}" for b in FOULING.variant_study(variant).map_batches for e in EDGES["kinds"]]


def fouling_edge_inputs(wildcards):
    check_target_number("step", wildcards.step, f"fouling edges of {wildcards.fvariant}")
    step = int(wildcards.step)
    if step == 0:
        return {"outcomes": f"results/fouling/{wildcards.fvariant}/outcomes.csv"}
    previous = checkpoints.fouling_edge.get(fvariant=wildcards.fvariant, step=str(step - 1)).output.state
    study = FOULING.variant_study(wildcards.fvariant)
    speeds = fouling_edges.next_speeds(json.loads(Path(previous).read_text())["edges"])
    members = [
        fouling.impact_path(wildcards.fvariant, study.f["bed"], b, v, k) for b, v in speeds for k in study.members()
    ]
    return {"previous": previous, "members": members}


checkpoint fouling_edge:
    input:
        unpack(fouling_edge_inputs),
        sources=[SUMMARY_STAMP, str(Path(workflow.basedir, "postprocess", "fouling_edges.py"))],
    output:
        state="results/fouling/{fvariant}/edges/step{step}.json",
    log:
        "logs/fouling/{fvariant}/edges/step{step}.log",
    localrule: True
    run:
        if int(wildcards.step) == 0:
            import pandas as pd

            edges = fouling_edges.begin(pd.read_csv(input.outcomes), edge_keys(wildcards.fvariant), EDGES["width"])
        else:
            members = list(getattr(input, "members", []))
            ensemble = fouling_analysis.collect(members) if members else None
            edges = fouling_edges.advance(json.loads(Path(input.previous).read_text())["edges"], ensemble)
        write_json(output.state, {"variant": wildcards.fvariant, "step": int(wildcards.step), "edges": edges})
        job_log(
            log[0],
            fouling_edges.describe(edges),
        )


def edge_finals(variants):
    """Every configured variant's last step (as many steps as the widest bracket of its speeds needs),
    by variant."""
    out = {}
    for v in variants:
        study = FOULING.variant_study(v)
        out[v] = fouling.edge_path(v, fouling.edge_steps(study.speeds, EDGES["width"]))
    return out


def fouling_edge_finals(wildcards):
    return edge_finals(EDGES["variants"])


rule fouling_edges:
    input:
        unpack(fouling_edge_finals),
    output:
        csv="results/tables/fouling_edges.csv",
        png=report("results/figures/fouling_edges.png", caption="report/fouling_edges.rst", category="Fouling layer"),
    log:
        "logs/figures/fouling_edges.log",
    localrule: True
    run:
        finals = dict(input.items())
        table = fouling_edges.read_table(finals, {v: edge_keys(v) for v in finals})
        Path(output.csv).parent.mkdir(parents=True, exist_ok=True)
        table.to_csv(output.csv, index=False)
        with DRAWING:
            fouling_figures.plot_edges(table, output.png)
        job_log(log[0], f"{int(table['edge_mps'].notna().sum())} of {len(table)} edges located")


# The picture of a bounce: the configured variant's first member of the batch at the speed where most
# of its incidents bounced, run again as it ran (the same start, step and bed) for its first `window`
# (or as long as it ran), with full-bed frames, and drawn cut open through the incident at its
# approach, its turn, its fastest rebound and the end.
BOUNCE = FOULING.f["bounce_picture"]
BOUNCE_DIR = "results/fouling/bounce_picture"


def bounce_picture_inputs(wildcards):
    study = FOULING.variant_study(BOUNCE["variant"])
    return {
        "outcomes": f"results/fouling/{BOUNCE['variant']}/outcomes.csv",
        "bed": FOULING.bed_run(BOUNCE["variant"], study.f["bed"]),
    }


rule fouling_bounce_run:
    input:
        unpack(bounce_picture_inputs),
        engine=ENGINE,
        sources=RUN_STAMP,
    output:
        record=f"{BOUNCE_DIR}/run/run.json",
        choice=f"{BOUNCE_DIR}/choice.json",
    log:
        "logs/fouling/bounce_picture.run.log",
    params:
        picture=json.dumps(BOUNCE, sort_keys=True),
    run:
        import pandas as pd

        chosen = fouling_analysis.choose_bounce(pd.read_csv(input.outcomes), BOUNCE["batch"])
        if chosen is None:
            raise ValueError(
                f"no incident of batch {BOUNCE['batch']} bounced on variant {BOUNCE['variant']}: nothing to draw "
                "(config fouling.bounce_picture)"
            )
        v, k = chosen
        study = FOULING.variant_study(BOUNCE["variant"])
        original = json.loads(
            Path(fouling.impact_path(BOUNCE["variant"], study.f["bed"], BOUNCE["batch"], v, k)).read_text()
        )
        choice = {
            "variant": BOUNCE["variant"],
            "batch": BOUNCE["batch"],
            "v_mps": v,
            "member": k,
            "t_end_s": original["t_end_s"],
            "frames": BOUNCE["frames"],
            "window_s": BOUNCE["window"],
            "original_outcome": original["outcome"],
            "original_rebound_ratio": original["rebound_ratio"],
        }
        log_path = job_log(log[0], f"bounce picture: {choice}")
        simulate_impact(
            fouling.bounce_impact(FOULING, choice),
            Path(input.bed).parent,
            Path(output.record).parent,
            job_log=log_path,
        )
        write_json(output.choice, choice)


rule fouling_bounce_picture:
    input:
        record=f"{BOUNCE_DIR}/run/run.json",
        choice=f"{BOUNCE_DIR}/choice.json",
        sources=[SUMMARY_STAMP, str(Path(workflow.basedir, "postprocess", "fouling.py"))],
    output:
        summary=f"{BOUNCE_DIR}/summary.json",
        png=report("results/figures/fouling_bounce.png", caption="report/fouling_bounce.rst", category="Fouling layer"),
    log:
        "logs/figures/fouling_bounce.log",
    localrule: True
    run:
        choice = json.loads(Path(input.choice).read_text())
        imp = fouling.bounce_impact(FOULING, choice)
        study = FOULING.variant_study(choice["variant"])
        run_dir = Path(input.record).parent
        s = fouling_analysis.summarise(imp, run_dir, rise=study.f["classify"]["rise"], reach=study.classify_reach)
        with DRAWING:
            fouling_figures.render_bounce(run_dir, imp, s, output.png)
        job_log(log[0], f"the rerun: {s['outcome']} (originally {choice['original_outcome']}), drew {output.png}")


# the best entries of the mechanism study mapped at every speed (fouling.mechanisms.maps): their regime
# maps beside the configured study's, and their edges located as the configured study's are
def fouling_mechanism_map_inputs(wildcards):
    maps = mechanisms.maps(FOULING)
    return {
        **{f"outcomes/{v}": f"results/fouling/{v}/outcomes.csv" for v in maps},
        **{f"edges/{k}": p for k, p in edge_finals(maps).items()},
    }


rule fouling_mechanism_maps:
    input:
        unpack(fouling_mechanism_map_inputs),
    output:
        csv="results/tables/fouling_mechanism_edges.csv",
        png=report(
            "results/figures/fouling_mechanism_maps.png",
            caption="report/fouling_mechanism_maps.rst",
            category="Fouling layer",
        ),
        edges=report(
            "results/figures/fouling_mechanism_edges.png",
            caption="report/fouling_edges.rst",
            category="Fouling layer",
        ),
    log:
        "logs/figures/fouling_mechanism_maps.log",
    localrule: True
    params:
        labels={v: (v if v != "main" else "as configured") for v in mechanisms.maps(FOULING)},
    run:
        import pandas as pd

        regs = {
            params.labels[k.split("/", 1)[1]]: fouling_analysis.regimes(pd.read_csv(p))
            for k, p in input.items()
            if k.startswith("outcomes/")
        }
        finals = {k.split("/", 1)[1]: p for k, p in input.items() if k.startswith("edges/")}
        table = fouling_edges.read_table(finals, {v: edge_keys(v) for v in finals})
        Path(output.csv).parent.mkdir(parents=True, exist_ok=True)
        table.to_csv(output.csv, index=False)
        with DRAWING:
            fouling_figures.plot_regime_maps(
                regs, output.png, "the configured study beside the mechanism study's mapped entries"
            )
            fouling_figures.plot_edges(table, output.edges)
        job_log(log[0], f"{len(regs)} maps, {int(table['edge_mps'].notna().sum())} of {len(table)} edges located")
