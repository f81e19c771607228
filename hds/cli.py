"""The ``hds`` command line (DESIGN §5).

Exit codes: 0 done; 1 the request is valid but has no answer (for example an unreachable goal);
2 invalid input or usage; 3 an internal error (a bug: rerun with ``--debug`` and report it).
Errors print as one line each, without a traceback, unless ``--debug`` is given.
"""

from __future__ import annotations

import functools
import json
import math
import os
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, NoReturn, ParamSpec, TypeVar

import typer
from rich.console import Console
from rich.table import Table

from hds import __version__
from hds.errors import HdsError, TaskSpecError, UnknownNameError

if TYPE_CHECKING:  # the commands import what they use: `hds --help` loads no NumPy or SciPy
    from pydantic import BaseModel

    from hds.automaton import Automaton, StateId, Transition
    from hds.demonstrations_on_demand import PluginDemonstrator
    from hds.executions import ExecutionRecord, TransitionOutcomes
    from hds.experiments import Runner
    from hds.planning import EventPath, LeastCostPlanner, Weights
    from hds.planning.diagnose import BandSuggestion
    from hds.plugins import Experiment, TaskPlugin
    from hds.spec import TaskDocument
    from hds.spec.models import DemonstrationSpec, TaskSpec

INTERNAL_ERROR = 3


class _Commands(typer.core.TyperGroup):
    """The command group: its commands' help lists flags without a type column (typer prints
    ``<bool>`` for every flag, ``--help`` included, where there is no value to give)."""

    def get_params(self, ctx: Any) -> Any:  # typer's vendored click types
        return _without_flag_types(super().get_params(ctx))

    def get_command(self, ctx: Any, cmd_name: str) -> Any:
        command = super().get_command(ctx, cmd_name)
        if command is not None:
            _without_flag_types(command.get_params(ctx))
        return command


def _without_flag_types(params: list[Any]) -> list[Any]:
    """``params`` with every flag's type column emptied."""
    for param in params:
        if getattr(param, "is_flag", False) and param.metavar is None:
            param.metavar = ""
    return params


app = typer.Typer(
    name="hds",
    help="Programming robots by demonstration with hybrid dynamic systems.",
    cls=_Commands,
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


def _reader_gone() -> NoReturn:
    """Standard output's reader went away (``hds … | head``): stop quietly and successfully,
    with stdout pointed at the null device so that nothing fails again at exit."""
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, sys.stdout.fileno())
    raise typer.Exit(0)


class _Console(Console):
    """A console that ends a command quietly when its pipe closes (rich exits 1)."""

    def on_broken_pipe(self) -> None:
        self.quiet = True
        _reader_gone()


out = _Console(highlight=False, soft_wrap=True)
if not out.is_terminal:  # pipes and files get full-width tables
    out.width = 160
err = Console(stderr=True, highlight=False, soft_wrap=True)

P = ParamSpec("P")
R = TypeVar("R")
HookT = TypeVar("HookT")

TaskFile = Annotated[
    Path,
    typer.Argument(
        help="A task file (YAML, language version 1), or an installed task that ships one "
        "(spindle).",
        show_default=False,
    ),
]
DispositionOption = Annotated[
    str | None, typer.Option("--disposition", "-d", help="A disposition declared in the file.")
]
WeightOption = Annotated[
    list[str] | None,
    typer.Option(
        "--weight",
        "-w",
        metavar="TERM=VALUE",
        help="Override one cost weight, e.g. time=10 (repeatable).",
    ),
]
FromOption = Annotated[str | None, typer.Option("--from", help="Start state (default: start).")]
ToOption = Annotated[str | None, typer.Option("--to", help="Goal state (default: goal).")]
JsonOption = Annotated[bool, typer.Option("--json", help="Print one JSON object.")]
WorkersOption = Annotated[
    int | None,
    typer.Option(
        "--workers",
        min=1,
        help="Local simulation processes (default: the cores, at most 4; 1: this process).",
        show_default=False,
    ),
]
ExecutionsOption = Annotated[
    Path | None,
    typer.Option(
        "--executions",
        help="Plan with this execution record too (the 'executed', 'executed_time' and "
        "'executed_reliability' terms; weigh them with -w executed=W).",
    ),
]
ExecutorOption = Annotated[
    str,
    typer.Option(
        "--executor", help="Where trials run: local (processes here) or dask (a Dask cluster)."
    ),
]
SchedulerOption = Annotated[
    str | None,
    typer.Option(
        "--scheduler", help="The Dask scheduler's address (tcp://HOST:8786) for --executor dask."
    ),
]
OutOption = Annotated[
    Path | None,
    typer.Option(
        "--out",
        help="Append every finished trial to this JSON-lines file; rerunning with it resumes.",
    ),
]
RecordOption = Annotated[
    Path | None,
    typer.Option(
        "--record",
        help="Write each trial's recording (trace and sensor channels, .npz + .json) here.",
    ),
]
QuietOption = Annotated[bool, typer.Option("--quiet", "-q", help="No progress bar on stderr.")]


class _State:
    debug = False


def _handled(command: Callable[P, R]) -> Callable[P, R]:
    """Print hds errors (and bugs) as messages with the right exit code, not tracebacks."""

    @functools.wraps(command)
    def wrapper(*args: P.args, **kwargs: P.kwargs) -> R:
        try:
            return command(*args, **kwargs)
        except HdsError as error:
            if _State.debug:
                raise
            _report(error)
            raise typer.Exit(error.exit_code) from None
        except (typer.Exit, typer.Abort):
            raise
        except BrokenPipeError:
            _reader_gone()
        except Exception as error:
            if _State.debug:
                raise
            err.print(
                f"internal error: {type(error).__name__}: {error} (rerun with --debug "
                "for the traceback and report it)",
                markup=False,
            )
            raise typer.Exit(INTERNAL_ERROR) from None

    return wrapper


def _report(error: HdsError) -> None:
    if isinstance(error, TaskSpecError):
        for diagnostic in error.diagnostics:
            err.print(str(diagnostic), markup=False)
        count = len(error.diagnostics)
        err.print(f"{count} error{'s' if count != 1 else ''}", markup=False)
    else:
        err.print(f"error: {error}", markup=False)


def _version(value: bool) -> None:
    if value:
        out.print(f"hds {__version__}")
        raise typer.Exit()


@app.callback()
def _main(
    debug: Annotated[bool, typer.Option("--debug", help="Show tracebacks of errors.")] = False,
    version: Annotated[
        bool,
        typer.Option(
            "--version", callback=_version, is_eager=True, help="Print the version and exit."
        ),
    ] = False,
) -> None:
    """Programming robots by demonstration with hybrid dynamic systems."""
    _State.debug = debug


def _load(file: Path, *, warn: bool = True) -> TaskDocument:
    """Read a task file (or the one the installed task ``file`` names ships), print its
    warnings (unless printed already), and segment any demonstration logs it names; the file
    must declare its automaton (a scene's is written by ``hds discover``)."""
    from hds.spec import read_task_document

    return _resolved(read_task_document(_shipped_or(file)), warn=warn)


def _shipped_or(file: Path) -> Path:
    """``file``, or where no such file is and an installed task of that name ships one, the
    task's own file (``hds plan spindle``)."""
    if file.exists() or file.suffix or len(file.parts) != 1:
        return file
    from hds.plugins import installed_tasks, load_task

    if str(file) not in {task.name for task in installed_tasks()}:
        return file
    return load_task(str(file)).task_file or file


def _resolved(document: TaskDocument, *, warn: bool = True) -> TaskDocument:
    """A read task document with its warnings printed, its recordings checked against the file
    (:func:`_check_recordings`) and its logs segmented (see :func:`_load`)."""
    from dataclasses import replace

    from hds.errors import UsageError
    from hds.plugins import resolve_logs

    file = document.file
    for warning in document.warnings if warn else ():
        err.print(str(warning), markup=False)
    if not document.spec.discovered:
        raise UsageError(
            f"{file}: the task has no states yet; run 'hds discover {file} -o FILE' to explore "
            "its scene and write them"
        )
    _check_recordings(document)  # located, the file named in the fix, before any log is read
    return replace(document, spec=resolve_logs(document.spec, Path(file).parent, document.source))


def _check_recordings(document: TaskDocument) -> None:
    """Located errors for recordings made from another version of the task file (the task's
    plugin knows what a recording depends on); nothing for a task without a plugin."""
    from hds.errors import Diagnostic, TaskSpecError
    from hds.plugins import load_task
    from hds.spec.yaml_source import format_loc

    name = document.spec.plugin
    if name is None:
        return
    stale = load_task(name).stale
    problems = stale(document.spec, Path(document.file)) if stale is not None else []
    if problems:
        marks = [(loc, message, document.source.mark_for(loc)) for loc, message in problems]
        raise TaskSpecError(
            [
                Diagnostic(document.file, m.line, m.column, format_loc(loc), message)
                for loc, message, m in marks
            ]
        )


def _unrecorded(document: TaskDocument) -> list[str]:
    """Waypoint demonstrations of a task file whose logs have not been recorded yet."""
    folder = Path(document.file).parent
    return [
        demo.name
        for demo in document.spec.demonstrations
        if demo.waypoints is not None
        and not (folder / str(demo.recording(document.spec.name))).exists()
    ]


def _state_arg(automaton: Automaton, text: str | None, default: StateId | None) -> StateId:
    """A state named on the command line, matched by its text against the declared ids (the
    task file's ``default`` when none is named)."""
    if text is None:
        if default is None:
            from hds.errors import UsageError

            raise UsageError("the task file declares no start or goal state; name it")
        return default
    for state in automaton:
        if str(state.id) == text:
            return state.id
    return automaton.state(text).id  # raises with a suggestion


def _weights(document: TaskDocument, disposition: str | None, weight: list[str] | None) -> Weights:
    from hds.planning import parse_weight_options, resolve_weights

    return resolve_weights(
        document.spec.dispositions, disposition, parse_weight_options(weight or [])
    )


def _fmt(value: float) -> str:
    """A cost or term for display: two decimals from 1 up (``77``, not ``76.9998``), three
    significant digits below; JSON output keeps the values (see :func:`_json_number`)."""
    if not math.isfinite(value):
        return str(value)
    if abs(value) >= 1 or value == 0:
        return f"{value:.2f}".rstrip("0").rstrip(".")
    return f"{value:.3g}"


def _json_number(value: float) -> float:
    """A computed cost for JSON, without float noise (``2.4``, not ``2.4000000000000004``):
    twelve significant digits, far beyond what a demonstration measures."""
    return float(f"{value:.12g}")


@app.command()
@_handled
def validate(file: TaskFile) -> None:
    """Check a task file; print every problem as FILE:LINE:COL: field: message."""
    from hds.automaton import Automaton
    from hds.spec import read_task_document

    file = _shipped_or(file)
    document = read_task_document(file)
    spec = document.spec
    unrecorded = _unrecorded(document)
    if spec.discovered and not unrecorded:
        document = _resolved(document)  # its recordings checked, its logs segmented
    else:
        _check_recordings(document)
        for warning in document.warnings:
            err.print(str(warning), markup=False)
    for warning in document.shape_warnings:
        err.print(str(warning), markup=False)
    if not spec.discovered:
        out.print(f"{file}: no states yet; 'hds discover {file} -o FILE' writes them", markup=False)
    else:
        from hds.executions import ExecutionRecord

        record = ExecutionRecord.beside(file)
        attempts = record.read(Automaton.from_spec(spec)) if record.path.exists() else []
        if attempts:  # a record that does not match the automaton: located errors
            out.print(f"{record.path}: ok ({len(attempts)} attempts recorded)", markup=False)
    if unrecorded:
        out.print(
            f"{file}: demonstrations not recorded yet ({', '.join(unrecorded)}); "
            f"'hds demonstrate {file} --all' records them",
            markup=False,
        )
    out.print(
        f"{file}: ok ({len(spec.states)} states, {len(spec.transitions)} transitions, "
        f"{len(spec.demonstrations)} demonstrations, {len(spec.dispositions)} "
        f"dispositions, {len(document.warnings) + len(document.shape_warnings)} warnings)",
        markup=False,
    )


@app.command()
@_handled
def schema(
    output: Annotated[Path | None, typer.Option("-o", "--output", help="Write to a file.")] = None,
) -> None:
    """Print the JSON Schema of the task language (for editors and linters)."""
    from hds.spec import json_schema

    text = json.dumps(json_schema(), indent=2) + "\n"
    if output is None:
        sys.stdout.write(text)
    else:
        from hds.io import write_atomic

        write_atomic(_output_with_suffix(output, (".json",), "a JSON Schema"), text)


@app.command()
@_handled
def db(
    file: TaskFile,
    disposition: DispositionOption = None,
    weight: WeightOption = None,
    diagnose: Annotated[
        bool,
        typer.Option(
            "--diagnose",
            help="Also report states whose demonstrated entries spread in a channel while "
            "their exits depend on it, with the refine: band that would split them (the task "
            "plugin reads the channels from the demonstration logs).",
        ),
    ] = False,
    as_json: JsonOption = False,
    executions: ExecutionsOption = None,
) -> None:
    """Print the demonstration database: N, T, R, L and the costs per demonstrated transition
    (with --executions, also the robot's completions s, failures f and where they landed)."""
    from hds.planning import LeastCostPlanner

    document = _load(file)
    suggestions = _diagnosis(file) if diagnose else None
    weights = _weights(document, disposition, weight)
    planner = LeastCostPlanner.for_spec(document.spec, weights, _outcomes(document, executions))
    database = planner.database
    rows: list[dict[str, Any]] = []
    for row, record in enumerate(database.records()):
        terms = dict(zip(planner.term_names, planner.term_costs[row].tolist(), strict=True))
        robot = {}
        if executions is not None:
            landed = database.landed.get((record.source, record.target), {})
            robot = {
                "s": int(database.executed_successes[row]),
                "f": int(database.executed_failures[row]),
                "landed": {str(k): n for k, n in landed.items()},
            }
        rows.append(
            {
                "from": record.source,
                "to": record.target,
                "N": record.count,
                "T": record.mean_duration_s,
                "R": record.reliability,
                "L": record.length,
                **robot,
                "terms": terms,
                "cost": float(planner.edge_cost[row]),
            }
        )
    if as_json:
        sys.stdout.write(
            json.dumps(
                {
                    "task": document.spec.name,
                    "disposition": disposition,
                    "weights": weights,
                    "N_max": database.max_count,
                    "transitions": rows,
                    **(
                        {}
                        if suggestions is None
                        else {"diagnosis": [_suggestion_json(s) for s in suggestions]}
                    ),
                },
                indent=2,
            )
            + "\n"
        )
        return
    table = Table(
        title=f"{document.spec.name}: demonstration database (N_max = {database.max_count})"
    )
    table.caption = f"T in seconds, R = A·S; C = weighted sum ({_weights_text(weights)})"
    robot_columns = ("s", "f", "landed") if executions is not None else ()
    for column in ("from", "to", "N", "T", "R", "L", *robot_columns, *planner.term_names, "C"):
        table.add_column(column, justify="right")
    for entry in rows:
        robot_cells = (
            (
                str(entry["s"]),
                str(entry["f"]),
                ", ".join(f"{k}×{n}" for k, n in entry["landed"].items()) or "—",
            )
            if executions is not None
            else ()
        )
        table.add_row(
            str(entry["from"]),
            str(entry["to"]),
            str(entry["N"]),
            _fmt(entry["T"]),
            str(entry["R"]),
            str(entry["L"]),
            *robot_cells,
            *(_fmt(v) for v in entry["terms"].values()),
            _fmt(entry["cost"]),
        )
    out.print(table)
    if suggestions is not None:
        _print_diagnosis(suggestions)


def _diagnosis(file: Path) -> list[BandSuggestion]:
    """The band suggestions of a task file, from its plugin's demonstrated entries."""
    from hds.errors import UsageError
    from hds.planning.diagnose import suggest_bands

    plugin, _, _ = _plugin_offering(
        str(file), "entries", "records no continuous channels to diagnose (no entries hook)"
    )
    entries = plugin.entries
    if entries is None:  # _plugin_offering checked it
        raise UsageError(f"task {file} records no continuous channels to diagnose")
    return suggest_bands(entries(file))


def _suggestion_json(suggestion: BandSuggestion) -> dict[str, object]:
    return {
        "state": suggestion.state,
        "channel": suggestion.channel,
        "boundary": suggestion.boundary,
        "gap": suggestion.gap,
        "spread": list(suggestion.spread),
        "exits_below": {str(k): v for k, v in suggestion.below.items()},
        "exits_above": {str(k): v for k, v in suggestion.above.items()},
    }


def _print_diagnosis(suggestions: list[BandSuggestion]) -> None:
    if not suggestions:
        out.print("diagnosis: no state's exits are separated by a channel at its entries")
        return
    table = Table(title="diagnosis: states whose exits depend on a channel at entry")
    for column in ("state", "channel", "entries", "exits below", "boundary", "exits above"):
        table.add_column(column, justify="right" if column == "boundary" else "left")
    for s in suggestions:
        table.add_row(
            str(s.state),
            s.channel,
            f"{_fmt(s.spread[0])} … {_fmt(s.spread[1])}",
            ", ".join(f"{k} ×{v}" for k, v in s.below.items()),
            _fmt(s.boundary),
            ", ".join(f"{k} ×{v}" for k, v in s.above.items()),
        )
    out.print(table)
    from hds.planning.diagnose import merged_boundaries

    units = {"compression": "bands_m", "theta": "bands_deg"}
    lines = [
        f"  - {{channel: {channel}, {units.get(channel, 'bands')}: "
        f"[{', '.join(f'{b:.4g}' for b in boundaries)}]}}"
        for channel, boundaries in merged_boundaries(suggestions).items()
    ]
    out.print(
        "to split them, refine by these boundaries (or the first rows' alone) and run "
        "'hds discover' again:\nrefine:\n" + "\n".join(lines),
        markup=False,
    )


def _weights_text(weights: Weights) -> str:
    return ", ".join(f"{term}={_fmt(value)}" for term, value in weights.items())


def plan_json(
    task: str, disposition: str | None, weights: Weights, path: EventPath
) -> dict[str, object]:
    """The ``hds plan --json`` object of DESIGN §5."""
    return {
        "task": task,
        "disposition": disposition,
        "weights": dict(weights),
        "start": path.states[0],
        "goal": path.states[-1],
        "path": list(path.states),
        "cost": _json_number(path.cost),
        "transitions": [
            {
                "from": step.source,
                "to": step.target,
                "cost": _json_number(step.cost),
                "terms": {term: _json_number(value) for term, value in step.terms.items()},
            }
            for step in path.steps
        ],
    }


@dataclass(frozen=True)
class _Request:
    """A planning request from the command line: the task, its weights and the endpoints."""

    document: TaskDocument
    weights: Weights
    planner: LeastCostPlanner
    start: StateId
    goal: StateId


def _request(
    file: Path,
    disposition: str | None,
    weight: list[str] | None,
    start: str | None,
    goal: str | None,
    executions: Path | None = None,
) -> _Request:
    from hds.planning import LeastCostPlanner

    document = _load(file)
    weights = _weights(document, disposition, weight)
    planner = LeastCostPlanner.for_spec(document.spec, weights, _outcomes(document, executions))
    begin = _state_arg(planner.automaton, start, document.spec.start)
    end = _state_arg(planner.automaton, goal, document.spec.goal)
    return _Request(document, weights, planner, begin, end)


def _outcomes(
    document: TaskDocument, executions: Path | None
) -> dict[Transition, TransitionOutcomes] | None:
    """The robot's outcomes per transition in the record ``--executions`` names (None: none)."""
    if executions is None:
        return None
    from hds.automaton import Automaton
    from hds.executions import ExecutionRecord, attempt_outcomes

    if not executions.is_file():
        from hds.errors import UsageError

        raise UsageError(f"--executions {executions}: no such execution record")
    return attempt_outcomes(ExecutionRecord(executions).read(Automaton.from_spec(document.spec)))


@app.command()
@_handled
def plan(
    file: TaskFile,
    disposition: DispositionOption = None,
    weight: WeightOption = None,
    start: FromOption = None,
    goal: ToOption = None,
    as_json: JsonOption = False,
    executions: ExecutionsOption = None,
    sweep: Annotated[
        list[str] | None,
        typer.Option(
            "--sweep",
            metavar="TERM",
            help="Vary this term's weight over --range, the others as given, and print which "
            "path is chosen where (paper 1, Figure 6); repeatable, or 'all' for every term.",
            show_default=False,
        ),
    ] = None,
    value_range: Annotated[
        str,
        typer.Option(
            "--range",
            metavar="LOW:HIGH",
            help="The swept weight's range (from LOW > 0: log-spaced); by default from a tenth "
            "to a hundred times the others' unit weight.",
        ),
    ] = "0.1:100",
    steps: Annotated[
        int, typer.Option("--steps", min=2, max=10_000, help="Samples of the swept range.")
    ] = 41,
    output: Annotated[
        Path | None,
        typer.Option(
            "-o",
            "--output",
            help="With --sweep: draw the bands to OUT.png, .svg or .pdf.",
            show_default=False,
        ),
    ] = None,
) -> None:
    """The least-cost event path over demonstrated transitions, with its cost breakdown; with
    --sweep, the paths chosen as one weight varies."""
    from hds.errors import UsageError

    request = _request(file, disposition, weight, start, goal, executions)
    if output is not None and not sweep:
        raise UsageError(f"-o {output}: give --sweep TERM (the figure is the sweep's)")
    if sweep:
        _plan_sweep(request, disposition, sweep, value_range, steps, output, as_json)
        return
    document, weights = request.document, request.weights
    path = request.planner.plan(request.start, request.goal)
    if as_json:
        result = plan_json(document.spec.name, disposition, weights, path)
        sys.stdout.write(json.dumps(result, indent=2) + "\n")
        return
    name = disposition or "default weights"
    out.print(f"[bold]{document.spec.name}[/bold] · {name} ({_weights_text(weights)})")
    out.print(f"path: {' → '.join(str(s) for s in path.states)}   cost: {_fmt(path.cost)}")
    if not path.steps:
        return
    weighted = " + ".join(f"{_fmt(w)}·{term}" for term, w in weights.items())
    table = Table(caption=f"each column a cost term of the step; C = {weighted}")
    table.add_column("from", justify="right")
    table.add_column("to", justify="right")
    for term in weights:
        table.add_column(term, justify="right")
    table.add_column("C", justify="right")
    for step in path.steps:
        table.add_row(
            str(step.source),
            str(step.target),
            *(_fmt(step.terms[t]) for t in weights),
            _fmt(step.cost),
        )
    out.print(table)


def _plan_sweep(
    request: _Request,
    disposition: str | None,
    terms: list[str],
    value_range: str,
    steps: int,
    output: Path | None,
    as_json: bool,
) -> None:
    """``hds plan --sweep``: per term, the bands of its weight and the path chosen in each."""
    from hds.errors import UsageError
    from hds.planning.sweep import parse_range, path_letters, sweep_weight
    from hds.planning.sweep_figure import draw_sweeps, path_text

    weights = request.weights
    names = list(weights) if "all" in terms else list(dict.fromkeys(terms))
    if unknown := [t for t in names if t not in weights]:
        raise UsageError(
            f"--sweep {unknown[0]}: not a term of these weights; use {', '.join(weights)} or all"
        )
    if output is not None and output.suffix.lower() not in (".png", ".svg", ".pdf"):
        raise UsageError(f"-o {output}: choose a .png, .svg or .pdf file")
    bounds = parse_range(value_range)
    planner = request.planner
    sweeps = [
        sweep_weight(
            planner.automaton,
            planner.database,
            weights,
            term,
            request.start,
            request.goal,
            bounds,
            steps,
        )
        for term in names
    ]
    letters = path_letters(sweeps)
    name = request.document.spec.name
    if output is not None:
        title = f"{name}: the path chosen as one weight varies ({disposition or 'default weights'})"
        draw_sweeps(sweeps, letters, output, title)
    if as_json:
        result = {
            "task": name,
            "disposition": disposition,
            "weights": dict(weights),
            "range": list(bounds),
            "steps": steps,
            "paths": {letter: list(path) for path, letter in letters.items()},
            "sweeps": {
                s.term: [{"from": b.low, "to": b.high, "path": letters[b.path]} for b in s.bands]
                for s in sweeps
            },
        }
        sys.stdout.write(json.dumps(result, indent=2) + "\n")
        return
    out.print(
        f"[bold]{name}[/bold] · one weight swept over {_fmt(bounds[0])}–{_fmt(bounds[1])}, "
        f"the others as in {disposition or 'the default weights'} ({_weights_text(weights)})"
    )
    for sweep in sweeps:
        bands = ", ".join(f"{letters[b.path]} {_fmt(b.low)}–{_fmt(b.high)}" for b in sweep.bands)
        out.print(f"{sweep.term}: {bands}", markup=False)
    for path, letter in letters.items():
        out.print(f"{letter}: {path_text(path)}", markup=False)
    if output is not None:
        out.print(f"wrote {output}", markup=False)


@app.command()
@_handled
def draw(
    file: TaskFile,
    output: Annotated[
        Path,
        typer.Option("-o", "--output", help="OUT.png, .svg, .pdf or .dot.", show_default=False),
    ],
    disposition: DispositionOption = None,
    weight: WeightOption = None,
    start: FromOption = None,
    goal: ToOption = None,
    executions: ExecutionsOption = None,
    folded: Annotated[
        bool,
        typer.Option(
            "--folded",
            help="Fold refined states into their contact formation, one node each (a big "
            "refined automaton in a picture that fits a page); not with .dot.",
        ),
    ] = False,
) -> None:
    """Draw the automaton with the planned path highlighted (DOT text with -o OUT.dot)."""
    from hds.drawing import draw as draw_automaton
    from hds.errors import NoPathError, UsageError

    if output.suffix.lower() not in (".png", ".svg", ".pdf", ".dot"):
        raise UsageError(f"-o {output}: choose a .png, .svg, .pdf or .dot file")
    if folded and output.suffix.lower() == ".dot":
        raise UsageError(f"-o {output} --folded: DOT is drawn whole; choose .png, .svg or .pdf")
    request = _request(file, disposition, weight, start, goal, executions)
    try:
        states: tuple[StateId, ...] = request.planner.plan(request.start, request.goal).states
    except NoPathError as error:
        err.print(f"note: {error}; drawing the automaton without a path", markup=False)
        states = ()
    title = request.document.spec.name + (f" — {disposition}" if disposition else "")
    draw_automaton(
        request.planner.automaton,
        output,
        start=request.start,
        path=states,
        demonstrated=request.planner.database.transitions,
        title=title,
        folded=folded,
    )
    out.print(f"wrote {output}", markup=False)


@app.command()
@_handled
def tasks() -> None:
    """List the installed task plugins (entry-point group hds.tasks)."""
    from hds.plugins import GROUP, installed_tasks

    found = installed_tasks()
    if not found:
        out.print(f"no task plugins installed (entry-point group {GROUP!r})", markup=False)
        return
    table = Table()
    for column in ("task", "entry point", "distribution"):
        table.add_column(column)
    for entry in found:
        table.add_row(entry.name, entry.target, entry.distribution)
    out.print(table)


def _extra_settings(words: list[str]) -> dict[str, str | bool]:
    """``["--variant", "joint", "--seed=2"]`` → ``{"variant": "joint", "seed": "2"}``."""
    from hds.errors import UsageError

    values: dict[str, str | bool] = {}
    index = 0
    while index < len(words):
        word = words[index]
        if not word.startswith("--") or len(word) < 3:
            raise UsageError(f"unexpected argument {word!r}; experiment settings are --NAME VALUE")
        key, sep, value = word[2:].partition("=")
        if not sep:
            following = words[index + 1] if index + 1 < len(words) else None
            if following is None or following.startswith("--"):
                value = "true"
            else:
                value = following
                index += 1
        values[key.replace("-", "_")] = value
        index += 1
    return values


def _settings_help(model: type[BaseModel]) -> str:
    lines = []
    for name, field in model.model_fields.items():
        default = field.get_default(call_default_factory=True)
        lines.append(
            f"  --{name.replace('_', '-')} (default {default!r}): {field.description or ''}"
        )
    return "\n".join(lines)


def _validate_settings(experiment: Experiment, values: dict[str, object]) -> BaseModel:
    from pydantic import ValidationError

    from hds.errors import UsageError

    model = experiment.settings
    try:
        return model.model_validate(values)
    except ValidationError as error:
        problems = []
        for item in error.errors():
            option = "--" + "-".join(str(part) for part in item["loc"]).replace("_", "-")
            if item["type"] == "extra_forbidden":
                valid = [f"--{n.replace('_', '-')}" for n in model.model_fields]
                import difflib

                close = difflib.get_close_matches(option, valid, n=1)
                hint = f"; did you mean {close[0]}?" if close else ""
                problems.append(f"{option}: unknown setting (valid: {', '.join(valid)}){hint}")
            else:
                problems.append(f"{option}: {item['msg']}, got {item.get('input')!r}")
        raise UsageError("; ".join(problems)) from None


@app.command(
    context_settings={
        "allow_extra_args": True,
        "ignore_unknown_options": True,
        "help_option_names": [],  # --help is handled below: it lists the experiment's settings
    }
)
@_handled
def experiment(
    ctx: typer.Context,
    name: Annotated[
        str, typer.Argument(help="The experiment, e.g. peg-generalization.", show_default=False)
    ],
    as_json: JsonOption = False,
    plot: Annotated[
        Path | None,
        typer.Option(
            "--plot", help="Draw the result to a PNG; the JSON result is written beside it."
        ),
    ] = None,
    settings: Annotated[
        bool, typer.Option("--settings", help="List the experiment's settings and exit.")
    ] = False,
    workers: WorkersOption = None,
    executor: ExecutorOption = "local",
    scheduler: SchedulerOption = None,
    results: OutOption = None,
    record: RecordOption = None,
    quiet: QuietOption = False,
) -> None:
    """Run a plugin's experiment; settings are given as --NAME VALUE (--trials N, --seed S …).
    'hds experiment NAME --help' lists them."""
    from hds.plugins import find_experiment

    if name in ("--help", "-h"):
        out.print(ctx.get_help(), markup=False)
        out.print(f"\nexperiments: {', '.join(_experiment_names())}", markup=False)
        return
    found = find_experiment(name)
    if "--help" in ctx.args or "-h" in ctx.args:
        out.print(ctx.get_help(), markup=False)
        settings = True
    if settings:
        out.print(f"{found.name}: {found.summary}\n{_settings_help(found.settings)}", markup=False)
        return
    validated = _validate_settings(found, dict(_extra_settings(list(ctx.args))))
    runner = _runner(workers, executor, scheduler, results, record, quiet or _piped_json(as_json))
    _print_experiment(found, found.run(validated, runner), plot, as_json)


def _print_experiment(
    found: Experiment, result: dict[str, Any], plot: Path | None, as_json: bool
) -> None:
    """An experiment's result: drawn to ``plot`` (its JSON beside it), printed as JSON or as
    the experiment's report."""
    text = json.dumps(result, indent=2) + "\n"
    if plot is not None:
        from hds.io import write_atomic

        if found.plot is None:
            from hds.errors import UsageError

            raise UsageError(f"experiment {found.name!r} draws no plot")
        found.plot(result, plot)
        write_atomic(plot.with_suffix(".json"), text)
    if as_json:
        sys.stdout.write(text)
    elif found.report is not None:
        out.print(found.report(result), markup=False)
    else:
        out.print(text, markup=False)


TaskArgument = Annotated[
    str,
    typer.Argument(
        help="An installed task plugin, or a task file (one with a 'scene:' needs no plugin code).",
        show_default=False,
    ),
]


def _experiment_names() -> list[str]:
    from hds.plugins import installed_tasks, load_task

    return sorted(
        experiment.name
        for entry in installed_tasks()
        for experiment in load_task(entry.name).experiments
    )


def _piped_json(as_json: bool) -> bool:
    """``--json`` to a pipe or file: a script is reading, progress would only be noise."""
    return as_json and not sys.stdout.isatty()


def _runner(
    workers: int | None,
    executor: str,
    scheduler: str | None,
    results: Path | None,
    record: Path | None,
    quiet: bool,
) -> Runner:
    """The experiment runner the options describe."""
    from hds.errors import UsageError
    from hds.experiments import Runner, RunnerOptions
    from hds.experiments.executors import default_workers

    if executor not in ("local", "dask"):
        raise UsageError(f"unknown --executor {executor!r}: use local or dask")
    if executor == "dask" and workers is not None:
        raise UsageError("--workers is for --executor local; a Dask cluster has its own workers")
    if results is not None and results.suffix != ".jsonl":
        raise UsageError(f"--out {results}: a result file's name ends in .jsonl")
    if record is not None and record.exists() and not record.is_dir():
        raise UsageError(f"--record {record}: a regular file; give a folder for the recordings")
    options = RunnerOptions(
        workers=workers or default_workers(),
        executor="dask" if executor == "dask" else "local",
        scheduler=scheduler,
        out=results,
        record=record,
        progress=not quiet,
    )
    return Runner(options)


def _failure_text(failure: dict[str, Any]) -> str:
    """A failed trial's location in one line: reason, state, desired transition, time, pose,
    formation met (whichever the plugin reports), then any other field."""
    known = ("trial", "reason", "state", "desired", "time_s", "pose", "formation", "explanation")
    words = [f"{failure.get('reason', 'failed')}"]
    if "state" in failure:
        words.append(f"in state {failure['state']}")
    if failure.get("desired"):
        words.append(f"desired {failure['desired']}")
    if "time_s" in failure:
        words.append(f"at t = {failure['time_s']} s")
    if failure.get("pose") is not None:
        words.append(f"pose {failure['pose']}")
    if "formation" in failure:
        words.append(f"formation {failure['formation']}")
    words += [f"{key} {value}" for key, value in failure.items() if key not in known]
    return ", ".join(words)


def _is_file(task: str) -> bool:
    return Path(task).suffix in (".yaml", ".yml") or Path(task).is_file()


def _plugin_offering(
    task: str, hook: str, missing: str, *, automaton: bool = True
) -> tuple[TaskPlugin, Path | None, bool]:
    """The plugin named ``task``, or the one that runs task file ``task`` (bound to the file
    when it binds); it must provide ``hook`` (else: ``task … missing``). Also the task file, if
    one was given, and whether the plugin was bound to it. Without ``automaton`` the file's
    automaton is not read (discovery replaces it)."""
    from hds.errors import UsageError
    from hds.plugins import load_task

    file = Path(task) if _is_file(task) else None
    if file is not None:
        from hds.spec import read_task_document

        document = read_task_document(file, without_automaton=not automaton)
        for warning in document.warnings:
            err.print(str(warning), markup=False)
        name = document.spec.plugin
        if name is None:
            raise UsageError(
                f"{file}: name the task plugin in 'task:' (or declare a 'scene:') to simulate it"
            )
        plugin = load_task(name)
        bound = plugin.bind is not None
        if plugin.bind is not None:
            plugin = plugin.bind(file)
    else:
        plugin, bound = load_task(task), False
    if getattr(plugin, hook) is None:
        raise UsageError(f"task {task!r} {missing}")
    return plugin, file, bound


def _output_with_suffix(output: Path, suffixes: tuple[str, ...], what: str) -> Path:
    """``output``, if its name says what it will hold (so that ``-o task.yaml`` cannot replace
    a task file with a picture); a usage error otherwise."""
    from hds.errors import UsageError

    if output.suffix.lower() not in suffixes:
        raise UsageError(
            f"-o {output}: this writes {what}; give a file name ending in {' or '.join(suffixes)}"
        )
    return output


def _offered(hook: HookT | None) -> HookT:
    """A plugin hook that :func:`_plugin_offering` has found (it refuses a plugin without)."""
    if hook is None:
        raise AssertionError("_plugin_offering checks the hook first")
    return hook


@app.command()
@_handled
def demonstrate(
    task: TaskArgument,
    strategy: Annotated[
        str | None,
        typer.Option(
            "--strategy",
            "-s",
            help="The demonstrator's strategy (for a task file: a demonstration's name).",
            show_default=False,
        ),
    ] = None,
    all_strategies: Annotated[
        bool, typer.Option("--all", help="Record every strategy (every waypoint demonstration).")
    ] = False,
    output: Annotated[
        Path | None,
        typer.Option(
            "-o",
            "--output",
            help="Folder for the log files (for a task file: default where its "
            "demonstrations are read from, log: or demos/TASK/NAME.npz).",
            show_default=False,
        ),
    ] = None,
    seed: Annotated[
        int,
        typer.Option(
            "--seed",
            help="Seed of a plugin's scripted demonstrator's variation (a task file's waypoint "
            "demonstrations are recorded on the nominal cell, the same for every seed).",
        ),
    ] = 0,
) -> None:
    """Record (scripted) demonstrations of a task as log files."""
    import difflib

    from hds.errors import UsageError

    plugin, file, bound = _plugin_offering(task, "demonstrate", "has no demonstrator")
    if all_strategies == (strategy is not None):
        raise UsageError("give --strategy NAME or --all")
    if not bound and output is None:
        raise UsageError("give -o DIR, the folder for the log files")
    if bound and output is not None:
        raise UsageError(
            f"{file}: its demonstrations are recorded where the file reads them (log: or "
            "demos/TASK/NAME.npz beside it); drop -o"
        )
    if all_strategies and not plugin.strategies:
        raise UsageError(f"task {task!r} has no demonstrations to record (declare waypoints)")
    names = list(plugin.strategies) if all_strategies or strategy is None else [strategy]
    for name in names:
        if name not in plugin.strategies:
            close = difflib.get_close_matches(str(name), list(plugin.strategies), n=1)
            hint = f"; did you mean {close[0]!r}?" if close else ""
            raise UnknownNameError(
                f"unknown strategy {name!r} (known: {', '.join(plugin.strategies)}){hint}"
            )
    record = _offered(plugin.demonstrate)
    for name in names:
        path = record(name, output, seed)
        out.print(f"wrote {path}", markup=False)
        for warning in plugin.check_log(path) if plugin.check_log is not None else ():
            err.print(f"warning: {warning}", markup=False)


@app.command()
@_handled
def render(
    task: TaskArgument,
    output: Annotated[
        Path,
        typer.Option(
            "-o", "--output", help="The PNG (or, with --trace, GIF) to write.", show_default=False
        ),
    ],
    trace: Annotated[
        Path | None,
        typer.Option(
            "--trace",
            help="A trial recorded with --record (its .npz): draw it as an animated GIF.",
            exists=True,
            dir_okay=False,
        ),
    ] = None,
) -> None:
    """Write a picture of a task's simulated scene, its features labelled; with --trace, an
    animation of a recorded trial."""
    if trace is not None:
        plugin, _, _ = _plugin_offering(task, "animate", "draws no recorded trials")
        _output_with_suffix(output, (".gif",), "an animated GIF")
        out.print(f"wrote {_offered(plugin.animate)(trace, output)}", markup=False)
        return
    plugin, _, _ = _plugin_offering(task, "render", "draws no scene")
    _output_with_suffix(output, (".png",), "a PNG picture")
    out.print(f"wrote {_offered(plugin.render)(output)}", markup=False)


@app.command()
@_handled
def export(
    task: TaskArgument,
    output: Annotated[
        Path,
        typer.Option("-o", "--output", help="The .mcap file to write.", show_default=False),
    ],
    demonstrations: Annotated[
        bool,
        typer.Option(
            "--demonstrations",
            help="Export the task's recorded demonstrations (and print the "
            "task-file entries that import the bag back).",
        ),
    ] = False,
    trials: Annotated[
        Path | None,
        typer.Option(
            "--trials",
            help="Export the trials recorded in this folder (by --record DIR).",
            exists=True,
            file_okay=False,
        ),
    ] = None,
) -> None:
    """Write demonstrations or recorded trials as a ROS 2 bag with MCAP storage: poses,
    wrenches, joint states, tf frames, the cell as markers, and for trials the discrete state
    (/hds/state) and events (/hds/event); Foxglove and rviz open it."""
    from hds.errors import UsageError

    if demonstrations == (trials is not None):
        raise UsageError("give exactly one of --demonstrations or --trials DIR")
    plugin, _, _ = _plugin_offering(task, "export", "exports no ROS bags")
    _output_with_suffix(output, (".mcap",), "a ROS 2 bag (MCAP)")
    out.print(_offered(plugin.export)(trials, output), markup=False)


@app.command()
@_handled
def discover(
    task: TaskArgument,
    output: Annotated[
        Path | None,
        typer.Option("-o", "--output", help="The task file to write.", show_default=False),
    ] = None,
    in_place: Annotated[
        bool,
        typer.Option(
            "--in-place",
            help="Write the automaton into the task file itself, keeping its comments and "
            "key order.",
        ),
    ] = False,
    budget_s: Annotated[
        float, typer.Option("--budget-s", help="Simulated seconds of exploration.")
    ] = 300.0,
    seed: Annotated[int, typer.Option("--seed", help="Seed of the exploration.")] = 0,
    include: Annotated[
        list[Path] | None,
        typer.Option(
            "--include",
            help="A demonstration log whose formations and transitions to add (repeatable; "
            "installed plugins).",
        ),
    ] = None,
    quiet: QuietOption = False,
) -> None:
    """Explore a simulated task and write its automaton as a task file (for a task file: the
    file with its states, transitions, start and goal filled in)."""
    from hds.errors import UsageError
    from hds.experiments.progress import BudgetProgress
    from hds.plugins import attach_logs
    from hds.spec.loader import read_task
    from hds.spec.writer import check_reads_back, write_in_place, write_task

    plugin, file, bound = _plugin_offering(task, "discover", "cannot be explored", automaton=False)
    output = _discover_output(output, in_place, file)
    if budget_s <= 0:
        raise UsageError(f"--budget-s must be positive, not {budget_s}")
    logs = list(include or [])
    if bound and logs:
        raise UsageError(
            f"{file}: a task file's own waypoint demonstrations are explored; drop --include"
        )
    if file is not None:  # what can be checked before minutes of exploration, is
        check_reads_back(read_task(file, without_automaton=True), output)
    explore = _offered(plugin.discover)
    with BudgetProgress("discover", budget_s, "simulated s", not quiet) as progress:
        spec, report = explore(budget_s, seed, logs, progress.update)
    if logs:  # the included logs are the task's demonstrations, segmented when it is read
        spec = attach_logs(spec, plugin.name, logs, output.parent)
    included = "".join(f" --include {log}" for log in logs)
    header = (
        f"Written by: hds discover {task} --budget-s {budget_s:g} --seed {seed}{included}\n{report}"
    )
    if in_place:
        write_in_place(spec, output)
    else:
        write_task(spec, output, header=header)
    out.print(f"{report}\nwrote {output}", markup=False)
    dead_ends = spec.dead_ends()
    if dead_ends:
        out.print(
            f"dead-end states: {', '.join(map(str, dead_ends))} (formations the exploration "
            "entered but never saw left; a trial that reaches one fails unless replanning "
            "finds a way on, so one beside a demonstrated path matters and a demonstration "
            "through it records its exits, one far from every demonstration does no harm; "
            "hds validate lists them, no other command repeats this)",
            markup=False,
        )


def _discover_output(output: Path | None, in_place: bool, file: Path | None) -> Path:
    """Where discover writes: ``-o FILE``, or the task file itself with ``--in-place``; never
    over its input without ``--in-place`` (that would drop the file's comments)."""
    from hds.errors import UsageError

    if in_place:
        if file is None:
            raise UsageError("--in-place writes into a task file: give the task file, not a name")
        if output is not None and not _same_file(output, file):
            raise UsageError("give either -o FILE or --in-place, not both")
        return file
    if output is None:
        raise UsageError("give -o FILE for the task file to write (or --in-place)")
    _output_with_suffix(output, (".yaml", ".yml"), "a task file")
    if file is not None and _same_file(output, file):
        raise UsageError(
            f"-o {output} is the task file being explored: give --in-place to write the "
            "automaton into it (its comments and key order are kept), or another -o FILE"
        )
    return output


def _same_file(a: Path, b: Path) -> bool:
    try:
        return a.resolve() == b.resolve() or (a.exists() and b.exists() and a.samefile(b))
    except OSError:
        return False


@app.command()
@_handled
def segment(
    task: TaskArgument,
    log: Annotated[Path, typer.Argument(help="A demonstration log.", show_default=False)],
    automaton: Annotated[
        Path | None,
        typer.Option("--automaton", help="Task file whose states to use (default: the plugin's)."),
    ] = None,
    demonstration: Annotated[
        str | None,
        typer.Option(
            "--demonstration",
            help="For a ROS bag: the task file's demonstration whose topics map its channels "
            "(default: the one whose log is this bag).",
        ),
    ] = None,
    as_json: JsonOption = False,
) -> None:
    """Turn a demonstration log (or ROS bag) into a state path with durations (ψ, α)."""
    from hds.errors import UsageError

    plugin, task_file, _ = _plugin_offering(task, "segment", "cannot segment logs")
    file = automaton or task_file or plugin.task_file
    if file is None:
        raise UsageError(f"task {task!r} ships no task file: give --automaton FILE")
    from hds.spec import read_task_document

    document = read_task_document(file)
    bagged = _bag_demonstration(document.spec, file, log, demonstration)
    spec = _resolved(document, warn=automaton is not None or task_file is None).spec
    segment_log = _offered(plugin.segment)
    if bagged is None:
        path, durations, report = segment_log(log, spec)
    else:
        path, durations, report = segment_log(log, spec, demonstration=bagged)
    result = {"log": str(log), "path": path, "durations": durations, **report}
    if as_json:
        sys.stdout.write(json.dumps(result, indent=2) + "\n")
        return
    out.print(f"path: {' → '.join(str(s) for s in path)}", markup=False)
    out.print("durations (s): " + ", ".join(f"{d:.2f}" for d in durations), markup=False)
    for key, value in report.items():
        if key != "warnings":
            out.print(f"{key}: {value}", markup=False)
    for warning in report.get("warnings", []):
        err.print(f"warning: {warning}", markup=False)


def _bag_demonstration(
    spec: TaskSpec, file: Path, log: Path, name: str | None
) -> DemonstrationSpec | None:
    """The demonstration of ``spec`` (task file ``file``) that maps the topics of bag ``log``:
    the one named ``name``, else the only one whose ``log:`` is this bag (None for a log that
    is not a bag)."""
    from hds.bags import is_bag
    from hds.errors import UsageError

    mapped = [demo for demo in spec.demonstrations if demo.topics is not None]
    if name is not None:
        found = next((demo for demo in mapped if demo.name == name), None)
        if found is None:
            names = ", ".join(demo.name for demo in mapped) or "none"
            raise UsageError(
                f"{file}: no demonstration {name!r} with topics (those with topics: {names})"
            )
        return found
    if not is_bag(log):
        return None
    reading = [d for d in mapped if _same_file(file.parent / str(d.log), log)]
    if len(reading) != 1:
        names = ", ".join(d.name for d in reading) or "none"
        raise UsageError(
            f"{log}: a bag is read by a demonstration's topic map; "
            + (
                f"{file} has no demonstration with log: {log.name} and topics"
                if not reading
                else f"several read it ({names})"
            )
            + ": give --demonstration NAME"
        )
    return reading[0]


@app.command()
@_handled
def run(
    task: Annotated[
        str,
        typer.Argument(
            help="An installed task plugin, or a task file (one with a 'scene:' needs no plugin "
            "code; another names its plugin in 'task:').",
            show_default=False,
        ),
    ],
    disposition: DispositionOption = None,
    dec: Annotated[
        str | None,
        typer.Option(
            "--dec",
            help="The discrete event controller the plugin offers (the planar plugins: "
            "contact, the contact-driven DEC, the default; feature, the feature-frame DEC; "
            "replay, paper 1's; force; peg_in_hole: force, the default, or dmp), or a class "
            "of one's own, module:Class or path/to/file.py:Class.",
            show_default=False,
        ),
    ] = None,
    monitor: Annotated[
        str | None,
        typer.Option(
            "--monitor",
            help="ψ (an EventDetector) or ψ and α (a ProcessMonitor) of one's own, "
            "module:Class or path/to/file.py:Class, where the plugin takes one (the planar "
            "plugins; default: the plugin's monitor).",
            show_default=False,
        ),
    ] = None,
    trials: Annotated[int, typer.Option("--trials", min=1, help="Executions.")] = 1,
    seed: Annotated[int, typer.Option("--seed", help="Seed of the randomised cells.")] = 0,
    replan: Annotated[
        bool, typer.Option("--replan/--no-replan", help="Replan after an unexpected event.")
    ] = False,
    as_json: JsonOption = False,
    workers: WorkersOption = None,
    executor: ExecutorOption = "local",
    scheduler: SchedulerOption = None,
    results: OutOption = None,
    record: RecordOption = None,
    quiet: QuietOption = False,
    gui: Annotated[
        bool, typer.Option("--gui", help="Show the one trial in PyBullet's window (a display).")
    ] = False,
    weight: WeightOption = None,
    learn: Annotated[
        bool,
        typer.Option(
            "--learn",
            help="Plan with the task's execution record (TASK.executions.jsonl; the 'executed' "
            "term weighed 30 unless -w names it) and add this run's attempts to it.",
        ),
    ] = False,
) -> None:
    """Execute the planned event path in simulation: successes, times, where failures were."""
    from hds.errors import UsageError
    from hds.plugins import RunRequest

    plugin, task_file, _ = _plugin_offering(task, "run", "cannot run plans in simulation")
    file = task_file
    if file is None:
        if plugin.task_file is None:
            raise UsageError(f"task {task!r} ships no task file: give a task file instead")
        file = plugin.task_file
    if gui:
        _check_display(trials, executor)
        workers = 1
    _load(file, warn=False)  # its logs must segment before any trial runs
    runner = _runner(workers, executor, scheduler, results, record, quiet or _piped_json(as_json))
    from hds.planning import parse_weight_options

    executions = _execution_record(plugin, task_file) if learn else None
    weights = parse_weight_options(weight or [])
    if learn:
        from hds.refine_rounds import EXECUTED_WEIGHT

        weights = {"executed": EXECUTED_WEIGHT, **weights}
    request = RunRequest(
        file,
        disposition,
        dec,
        trials,
        seed,
        replan,
        gui,
        weights,
        None if executions is None else executions.path,
        monitor=monitor,
    )
    result = dict(_offered(plugin.run)(request, runner))
    if executions is not None:
        from hds.refine_rounds import entries_of

        added = executions.append(entries_of(result, str(result.get("dec", dec)), None))
        result["attempts_recorded"] = {"file": str(executions.path), "added": added}
    if as_json:
        sys.stdout.write(json.dumps(result, indent=2) + "\n")
        return
    out.print(
        f"{result.get('task', task)} · {result.get('dec', dec)} · disposition "
        f"{disposition or 'balanced'} · "
        f"replanning {'on' if replan else 'off'} · seed {seed}",
        markup=False,
    )
    out.print(f"path: {' → '.join(str(s) for s in result['path'])}", markup=False)
    mean = result.get("mean_time_s")
    out.print(
        f"successes: {result['successes']}/{result['trials']}"
        + (f", mean time {mean:.2f} s" if mean is not None else ""),
        markup=False,
    )
    for reason, count in result.get("failures", {}).items():
        out.print(f"failure {reason}: {count}", markup=False)
    for index, path in enumerate(result.get("executed_paths", [])):
        out.print(f"trial {index}: {' → '.join(str(s) for s in path)}", markup=False)
    for failure in result.get("failed_trials", []):
        out.print(f"trial {failure.get('trial')} failed: {_failure_text(failure)}", markup=False)
        explanation = failure.get("explanation")
        if isinstance(explanation, dict):
            out.print(f"  what happened: {explanation.get('what')}", markup=False)
            if explanation.get("change"):
                out.print(f"  what to change: {explanation.get('change')}", markup=False)
    if record is not None:
        out.print(f"recordings: {record}/ (draw one: hds render FILE --trace NPZ -o trial.gif)")


@app.command(context_settings={"allow_extra_args": True, "ignore_unknown_options": True})
@_handled
def refine(
    ctx: typer.Context,
    task: Annotated[
        str,
        typer.Argument(
            help="An installed task plugin, or a task file (one with a 'scene:' needs no plugin "
            "code; another names its plugin in 'task:').",
            show_default=False,
        ),
    ],
    rounds: Annotated[int, typer.Option("--rounds", min=1, help="Rounds of refinement.")] = 3,
    trials: Annotated[
        int | None,
        typer.Option(
            "--trials",
            min=1,
            help="Executions per round (20); for a skill, the skill's own trial count.",
            show_default=False,
        ),
    ] = None,
    disposition: DispositionOption = None,
    weight: WeightOption = None,
    dec: Annotated[
        str | None,
        typer.Option(
            "--dec",
            help="The discrete event controller (default: the plugin's), by the plugin's "
            "name or a class of one's own, module:Class or path/to/file.py:Class.",
            show_default=False,
        ),
    ] = None,
    seed: Annotated[int, typer.Option("--seed", help="Seed of the rounds' cells.")] = 0,
    replan: Annotated[
        bool, typer.Option("--replan/--no-replan", help="Replan after an unexpected event.")
    ] = False,
    executions: Annotated[
        Path | None,
        typer.Option(
            "--executions",
            help="The execution record to learn from and add to (default: TASK.executions.jsonl "
            "beside the task file).",
        ),
    ] = None,
    plot: Annotated[
        Path | None, typer.Option("--plot", help="Draw success per round to a PNG.")
    ] = None,
    demonstrate: Annotated[
        str,
        typer.Option(
            "--demonstrate",
            help="none, or auto: after each round the plugin's demonstrator records the "
            "transitions to demonstrate again (beside the record, TASK.demonstrations/), "
            "learned from the next round on.",
        ),
    ] = "none",
    as_json: JsonOption = False,
    workers: WorkersOption = None,
    executor: ExecutorOption = "local",
    scheduler: SchedulerOption = None,
    quiet: QuietOption = False,
) -> None:
    """Refinement, PbD's fourth step: plan, execute, record every attempted transition, replan
    with what the robot did (the 'executed' cost term; weight 30 unless -w names it). A plugin
    that refines a learned skill (peg_in_hole: its DMP from the force DEC's insertions) does
    that when named, with its settings as --NAME VALUE ('hds refine NAME --settings')."""
    from hds.errors import UsageError
    from hds.executions import ExecutionRecord
    from hds.planning import DemonstrationDatabase, parse_weight_options
    from hds.plugins import RunRequest, load_task
    from hds.refine_rounds import EXECUTED_WEIGHT, plot_rounds
    from hds.refine_rounds import refine as refine_plan

    if demonstrate not in ("none", "auto"):
        raise UsageError(f"--demonstrate {demonstrate!r}: use none or auto")
    skill = None if _is_file(task) else load_task(task).refine_skill
    if skill is not None:
        plan_only = {
            "--disposition": disposition,
            "-w": weight,
            "--dec": dec,
            "--replan": replan or None,
            "--executions": executions,
            "--demonstrate": None if demonstrate == "none" else demonstrate,
        }
        given = [name for name, value in plan_only.items() if value]
        if given:
            raise UsageError(
                f"{', '.join(given)}: for refining a plan; {task!r} refines its skill "
                f"({skill.summary}); its settings: hds refine {task} --settings"
            )
        words = list(ctx.args)
        if "--settings" in words:
            out.print(
                f"{skill.name}: {skill.summary}\n{_settings_help(skill.settings)}", markup=False
            )
            return
        if plot is not None:
            _output_with_suffix(plot, (".png",), "a PNG picture")
        chosen: dict[str, object] = {"rounds": rounds, "seed": seed}
        if trials is not None:
            chosen["trials"] = trials
        validated = _validate_settings(skill, {**_extra_settings(words), **chosen})
        runner = _runner(workers, executor, scheduler, None, None, quiet or _piped_json(as_json))
        _print_experiment(skill, skill.run(validated, runner), plot, as_json)
        return
    if ctx.args:
        raise UsageError(
            f"unexpected {' '.join(ctx.args)!r}: settings as --NAME VALUE are for a task plugin "
            "that refines a skill (hds refine peg_in_hole --settings)"
        )
    trials = 20 if trials is None else trials

    plugin, task_file, _ = _plugin_offering(task, "run", "cannot run plans in simulation")
    file = task_file or plugin.task_file
    if file is None:
        raise UsageError(f"task {task!r} ships no task file: give a task file instead")
    if plot is not None:
        _output_with_suffix(plot, (".png",), "a PNG picture")
    from hds.automaton import Automaton

    document = _load(file, warn=False)
    automaton = Automaton.from_spec(document.spec)
    database = DemonstrationDatabase.from_spec(document.spec, automaton)
    record = ExecutionRecord(executions) if executions else _execution_record(plugin, task_file)
    record.read(automaton)  # a record of another automaton: a located error before any trial
    runner = _runner(workers, executor, scheduler, None, None, quiet or _piped_json(as_json))
    request = RunRequest(
        file,
        disposition,
        dec,
        trials,
        seed,
        replan,
        weights=parse_weight_options(weight or []),
        executions=record.path,
    )
    demonstrated = dict(zip(database.transitions, database.count.tolist(), strict=True))
    demonstrator = _demonstrator(demonstrate, plugin, document, automaton, record, seed)
    reports = refine_plan(
        _offered(plugin.run), request, runner, automaton, demonstrated, rounds, demonstrator
    )
    weights = {"executed": EXECUTED_WEIGHT, **request.weights}
    result = {
        "task": document.spec.name,
        "file": str(file),
        "disposition": disposition or "balanced",
        "weights": weights,
        "dec": reports[0]["dec"] if reports else dec,
        "seed": seed,
        "executions": str(record.path),
        "rounds": reports,
    }
    if plot is not None:
        plot_rounds(result, plot)
        from hds.io import write_atomic

        write_atomic(plot.with_suffix(".json"), json.dumps(result, indent=2) + "\n")
    if as_json:
        sys.stdout.write(json.dumps(result, indent=2) + "\n")
        return
    out.print(
        f"{document.spec.name} · {result['dec']} · disposition {disposition or 'balanced'} "
        f"({_weights_text(weights)} over it) · record {record.path}",
        markup=False,
    )
    for report in reports:
        for line in _round_lines(report):
            out.print(line, markup=False)
    if plot is not None:
        out.print(f"wrote {plot}", markup=False)


def _round_lines(report: dict[str, Any]) -> list[str]:
    """A plan refinement round as text: its result, what changed, what to demonstrate."""
    mean = report["mean_time_s"]
    lines = [
        f"round {report['round']}: {report['successes']}/{report['trials']}"
        + (f", mean time {mean:.2f} s" if mean is not None else "")
        + f", {report['attempts_added']} attempts recorded; path "
        + " → ".join(str(s) for s in report["path"])
    ]
    lines += [
        f"  {change['transition']}: robot {change['completed']} completed, "
        f"{change['failed']} failed, executed cost {change['executed_cost']}"
        for change in report["changed"]
    ]
    lines += [
        f"  demonstrate from {stranded['state']}: failures of {', '.join(stranded['from'])} "
        f"landed there {stranded['landed']} time(s), and no demonstration leads from it to "
        "the goal"
        for stranded in report["stranded"]
    ]
    lines += [
        f"  demonstrated {added['transition']}: {added['strategy']} (seed {added['seed']}) → "
        f"{added['log']}"
        for added in report["demonstrated"]
    ]
    lines += [
        f"  demonstrate {ask['transition']} again: the robot completed {ask['robot_completed']} "
        f"of {ask['robot_completed'] + ask['robot_failed']} attempts, "
        f"{ask['demonstrations']} demonstration(s)"
        for ask in report["ask_to_demonstrate"]
    ]
    return lines


def _demonstrator(
    mode: str,
    plugin: TaskPlugin,
    document: TaskDocument,
    automaton: Automaton,
    record: ExecutionRecord,
    seed: int,
) -> PluginDemonstrator | None:
    """``--demonstrate``: None, or the plugin's demonstrator writing beside the record."""
    from hds.errors import UsageError

    if mode == "none":
        return None
    if plugin.demonstrate is None or plugin.segment is None or not plugin.strategies:
        raise UsageError(
            f"--demonstrate auto: task {plugin.name!r} has no demonstrator (a plugin offers "
            "demonstrate, its strategies and segment); record the transitions asked for "
            "yourself and add them to the task file"
        )
    from hds.demonstrations_on_demand import PluginDemonstrator

    stem = record.path.name.removesuffix(".executions.jsonl").removesuffix(".jsonl")
    return PluginDemonstrator(
        plugin.demonstrate,
        plugin.segment,
        plugin.strategies,
        document.spec,
        automaton,
        record.path.with_name(f"{stem}.demonstrations"),
        seed,
    )


def _execution_record(plugin: TaskPlugin, task_file: Path | None) -> ExecutionRecord:
    """The execution record beside a task file given by path, or in the current folder for a
    plugin's own task (never inside an installed package)."""
    from hds.executions import ExecutionRecord

    if task_file is not None:
        return ExecutionRecord.beside(task_file)
    return ExecutionRecord(Path.cwd() / f"{plugin.name}.executions.jsonl")


def _check_display(trials: int, executor: str) -> None:
    """``--gui`` shows one local trial, and needs a display to show it on."""
    from hds.errors import UsageError

    if trials != 1 or executor != "local":
        raise UsageError("--gui shows one trial in this process: drop --trials and --executor")
    if sys.platform.startswith("linux") and not (
        os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
    ):
        raise UsageError(
            "--gui needs a display and this session has none (DISPLAY is not set); record the "
            "trial instead with --record DIR and draw it with "
            "'hds render FILE --trace DIR/NAME.npz -o trial.gif'"
        )


def main() -> None:
    """Console-script entry point."""
    exit_on_terminate()
    app()


def exit_on_terminate() -> None:
    """Turn SIGTERM (``kill``, a CI timeout) into an ordinary exit, so that an interrupted
    command still runs its clean-ups (an atomic write removes its temporary file)."""
    import signal

    def terminate(number: int, frame: object) -> None:
        raise SystemExit(128 + number)

    signal.signal(signal.SIGTERM, terminate)
