"""The report of a ``railforce uncertainty`` folder (``uncertainty.html.j2``): the robust
verdict on the first page, the ranges, the probability of violation per criterion, the
distribution of each governing value against its limit, the Sobol' indices as bars and the
convergence of the estimates with the number of samples; English and Ukrainian.

Everything is read from the folder as written (``uncertainty.json``, ``samples.csv``);
nothing is recomputed. The texts of this report are registered into
:data:`railforce.report.i18n.TEXTS` (a chain of tables) when this module is imported.
"""

from __future__ import annotations

import csv
import math
import textwrap
from pathlib import Path
from typing import Any

import numpy as np

from railforce.criteria import registry
from railforce.report.batch import _kind_label, _read_manifest, parameter_title
from railforce.report.i18n import TEXTS, Lang

MANIFEST = "uncertainty.json"
SAMPLES = "samples.csv"
#: at most this many criteria get panels in the figures (the deciding ones first)
MAX_PANELS = 6

_TEXTS: dict[str, dict[str, str]] = {
    "u_doc_title": {"en": "Uncertainty of the verdict", "uk": "Невизначеність висновку"},
    "u_title": {"en": "{case}: the verdict under the plausible values of {n} uncertain "
                      "parameters",
                "uk": "{case}: висновок за правдоподібних значень {n} невизначених "
                      "параметрів"},
    "u_design": {"en": "{runs} runs ({method} sampling, seed {seed}, N = {n}, sensitivity "
                       "{sens}); the probabilities are estimated over {prob} runs.",
                 "uk": "{runs} розрахунків (вибірка {method}, зерно {seed}, N = {n}, "
                       "чутливість {sens}); імовірності оцінено за {prob} розрахунками."},
    "u_sec_verdict": {"en": "Robust verdict", "uk": "Стійкий висновок"},
    "u_any": {"en": "The verdict (every criterion)", "uk": "Висновок (усі критерії)"},
    "u_satisfied_for_all": {
        "en": "{crit}: satisfied for every plausible combination sampled ({n} of {n}); the "
              "probability of violation is below {hi} (95 %, Clopper–Pearson).",
        "uk": "{crit}: виконано для кожної перевіреної правдоподібної комбінації ({n} з "
              "{n}); імовірність порушення нижча за {hi} (95 %, Клоппер–Пірсон)."},
    "u_violated_for_all": {
        "en": "{crit}: violated for every plausible combination sampled ({n} of {n}); the "
              "probability of violation is above {lo} (95 %, Clopper–Pearson).",
        "uk": "{crit}: порушено для кожної перевіреної правдоподібної комбінації ({n} з "
              "{n}); імовірність порушення вища за {lo} (95 %, Клоппер–Пірсон)."},
    "u_not_satisfied_for_all": {
        "en": "{crit}: satisfied in none of the {n} plausible combinations sampled: {v} "
              "violated, {u} undetermined (a failed run or one that left the model's range, "
              "never taken as safe).",
        "uk": "{crit}: не виконано в жодній з {n} перевірених комбінацій: {v} порушено, {u} "
              "не визначено (розрахунок не вдався або модель вийшла за межі застосовності; "
              "це ніколи не вважається безпечним)."},
    "u_dependent": {
        "en": "{crit}: depends on the parameters: violated in {v} of {n} plausible "
              "combinations ({p}), satisfied in {s}, undetermined in {u}; the probability of "
              "violation lies in {lo}–{hi} (95 %, Clopper–Pearson).",
        "uk": "{crit}: залежить від параметрів: порушено в {v} з {n} правдоподібних "
              "комбінацій ({p}), виконано в {s}, не визначено в {u}; імовірність порушення "
              "лежить у межах {lo}–{hi} (95 %, Клоппер–Пірсон)."},
    "u_flip": {
        "en": "With {param} from {a} to {b} it is not satisfied in {s0} of the samples, from "
              "{c} to {d} in {s1}.",
        "uk": "За {param} від {a} до {b} його не виконано в {s0} вибірок, від {c} до {d} — "
              "в {s1}."},
    "u_drivers": {"en": "Most influential: {items}.", "uk": "Найвпливовіші: {items}."},
    "u_driver": {"en": "{param} (S_T {idx}, 95 % CI {lo}–{hi})",
                 "uk": "{param} (S_T {idx}, 95 % ДІ {lo}–{hi})"},
    "u_sec_params": {"en": "Uncertain parameters and their ranges",
                     "uk": "Невизначені параметри та їхні діапазони"},
    "u_param": {"en": "parameter", "uk": "параметр"},
    "u_nominal": {"en": "nominal", "uk": "номінал"},
    "u_range": {"en": "range", "uk": "діапазон"},
    "u_reason": {"en": "reason", "uk": "обґрунтування"},
    "u_origin": {"en": "written in", "uk": "задано в"},
    "u_origin_preset": {"en": "vehicle file", "uk": "файлі екіпажа"},
    "u_origin_case": {"en": "case file", "uk": "файлі випадку"},
    "u_dist_uniform": {"en": "uniform {a}–{b}", "uk": "рівномірний {a}–{b}"},
    "u_dist_normal": {"en": "normal, mean {m}, sd {s}, within {a}–{b}",
                      "uk": "нормальний, середнє {m}, СКВ {s}, у межах {a}–{b}"},
    "u_dist_lognormal": {"en": "log-normal, median {m}, factor {f}, within {a}–{b}",
                         "uk": "логнормальний, медіана {m}, множник {f}, у межах {a}–{b}"},
    "u_dist_discrete": {"en": "one of {values}", "uk": "одне з {values}"},
    "u_sec_prob": {"en": "Probability of violation per criterion",
                   "uk": "Імовірність порушення за критеріями"},
    "u_criterion": {"en": "criterion", "uk": "критерій"},
    "u_counts": {"en": "satisfied / violated / undetermined",
                 "uk": "виконано / порушено / не визначено"},
    "u_p": {"en": "P(violation) [95 % CI]", "uk": "P(порушення) [95 % ДІ]"},
    "u_q": {"en": "governing value q05 / q50 / q95", "uk": "визначальне значення q05 / q50 / q95"},
    "u_inf_runs": {"en": "{n} run(s) at +∞ (a wheel lifted), not drawn",
                   "uk": "розрахунків з +∞ (відрив колеса): {n}, не показано"},
    "u_limit": {"en": "limit", "uk": "границя"},
    "u_prob_note": {
        "en": "The interval is Clopper–Pearson (exact binomial), from the violated runs alone "
              "to the violated and undetermined runs together, so it holds whatever the "
              "undetermined runs would have been; for quasi-random samples it is "
              "conservative. It holds under the ranges as stated above.",
        "uk": "Інтервал — Клоппера–Пірсона (точний біноміальний), від самих лише порушених "
              "розрахунків до порушених разом із невизначеними, тож він справедливий, якими "
              "б не були невизначені розрахунки; для квазівипадкових вибірок він "
              "консервативний. Він справедливий за вказаних вище діапазонів."},
    "u_sec_dist": {"en": "Governing values against their limits",
                   "uk": "Визначальні значення щодо їхніх границь"},
    "u_fig_dist": {"en": "Distribution of the governing value of each criterion over the {n} "
                         "probability samples; the dashed line is the limit.",
                   "uk": "Розподіл визначального значення кожного критерію за {n} "
                         "вибірками; штрихова лінія — границя."},
    "u_sec_sens": {"en": "Sensitivity", "uk": "Чутливість"},
    "u_fig_sens": {"en": "Sobol' indices (first-order S1, total S_T) with 95 % bootstrap "
                         "intervals, N = {n}; output: {output}.",
                   "uk": "Індекси Соболя (першого порядку S1, повні S_T) з 95 % бутстреп-"
                         "інтервалами, N = {n}; вихід: {output}."},
    "u_no_sobol": {"en": "This folder has no Sobol' indices (sensitivity: {s}).",
                   "uk": "У цій теці немає індексів Соболя (чутливість: {s})."},
    "u_out_not_satisfied": {"en": "not satisfied (0/1)", "uk": "не виконано (0/1)"},
    "u_out_margin": {"en": "margin", "uk": "запас"},
    "u_sec_conv": {"en": "Convergence with N", "uk": "Збіжність за N"},
    "u_fig_conv": {"en": "Running estimates over the first n probability samples: the share "
                         "of runs not satisfied (top) and the median margin (bottom).",
                   "uk": "Поточні оцінки за першими n вибірками: частка невиконаних "
                         "розрахунків (вгорі) і медіана запасу (внизу)."},
    "u_ax_samples": {"en": "probability samples n", "uk": "кількість вибірок n"},
    "u_ax_share": {"en": "share not satisfied", "uk": "частка невиконаних"},
    "u_ax_margin": {"en": "median margin", "uk": "медіана запасу"},
    "u_ax_count": {"en": "runs", "uk": "розрахунки"},
    "u_sec_reading": {"en": "How to read this", "uk": "Як це читати"},
    "u_reading": {
        "en": "Each run is the case with one plausible combination of the uncertain "
              "parameters; a run that failed or left the model's range is undetermined and "
              "counted, never dropped. The answer holds under the ranges as stated, each "
              "with its reason: a range that is too narrow, or a parameter left without one, "
              "is not in it. The model's limits and the criteria's sources apply to every "
              "run as to one (docs/uncertainty.md).",
        "uk": "Кожен розрахунок — це випадок з однією правдоподібною комбінацією невизначених "
              "параметрів; розрахунок, що не вдався або вийшов за межі застосовності моделі, "
              "не визначений і врахований, ніколи не відкинутий. Відповідь справедлива за "
              "вказаних діапазонів, кожен зі своїм обґрунтуванням: занадто вузький діапазон "
              "або параметр без діапазону до неї не входить. Межі моделі й джерела критеріїв "
              "стосуються кожного розрахунку, як і одного (docs/uncertainty.md)."},
    "u_sec_appendix": {"en": "Reproduction", "uk": "Відтворення"},
    "u_repro": {"en": "The runs are in the folder's cases/; this report was made by:",
                "uk": "Розрахунки — у підтеці cases/; цей звіт створено командою:"},
}

if not set(_TEXTS) <= set(TEXTS):
    if hasattr(TEXTS, "maps"):
        TEXTS.maps.append(_TEXTS)  # type: ignore[attr-defined]  # a ChainMap of tables
    else:  # pragma: no cover - a plain table
        TEXTS.update(_TEXTS)  # type: ignore[attr-defined]


def _f(v: Any) -> float | None:
    try:
        x = float(v)
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None


def _pct(lang: Lang, x: float | None) -> str:
    return "–" if x is None else lang.pct(x, 1)


def _infinite(v: Any) -> bool:
    try:
        return math.isinf(float(v))
    except (TypeError, ValueError):
        return False


def _sig(lang: Lang, x: Any) -> str:
    v = _f(x)
    if v is None and isinstance(x, int | float) and math.isinf(x):
        return "+∞" if x > 0 else "−∞"  # a lifted wheel's Y/Q, not a missing value
    return "–" if v is None else lang.sig(v, 3)


def _pname(key: str, lang: Lang) -> str:
    from railforce.case.sweep import parse_parameter

    try:
        path = parse_parameter(key)
    except ValueError:
        return key
    return parameter_title(key, list(path), lang)


def _dist_text(d: dict, lang: Lang) -> str:
    u = d.get("unit") or ""

    def q(v: Any) -> str:
        text = lang.sig(float(v), 4)
        return f"{text}\u00a0{lang.unit(u)}" if u else text
    kind = d.get("kind")
    if kind == "uniform":
        return lang.t("u_dist_uniform", a=q(d["from"]), b=q(d["to"]))
    if kind == "normal":
        return lang.t("u_dist_normal", m=q(d["mean"]), s=q(d["sd"]), a=q(d["from"]),
                      b=q(d["to"]))
    if kind == "lognormal":
        return lang.t("u_dist_lognormal", m=q(d["median"]), f=lang.sig(float(d["factor"]), 3),
                      a=q(d["from"]), b=q(d["to"]))
    return lang.t("u_dist_discrete", values=", ".join(str(v) for v in d.get("values", [])))


def _criterion(kind: str, lang: Lang) -> str:
    return lang.t("u_any") if kind == "any" else _kind_label(kind, lang)


def _verdict_text(kind: str, entry: dict, params: dict, lang: Lang) -> tuple[str, str]:
    """(css state, text) of one criterion's robust verdict in the report's language."""
    p = entry["probability"]
    v = entry["verdict"]
    crit = _criterion(kind, lang)
    n, nv, nu, ns = p["n"], p["violated"], p["undetermined"], p["satisfied"]
    lo, hi = _pct(lang, p.get("ci_low")), _pct(lang, p.get("ci_high"))
    status = v.get("status")
    if status == "satisfied_for_all":
        text, state = lang.t("u_satisfied_for_all", crit=crit, n=n, hi=hi), "pass"
    elif status == "violated_for_all":
        text, state = lang.t("u_violated_for_all", crit=crit, n=n, lo=lo), "fail"
    elif status == "not_satisfied_for_all":
        text, state = lang.t("u_not_satisfied_for_all", crit=crit, n=n, v=nv, u=nu), "open"
    else:
        text = lang.t("u_dependent", crit=crit, v=nv, n=n, p=_pct(lang, p.get("p_violated")),
                      s=ns, u=nu, lo=lo, hi=hi)
        state = "open"
        for flip in v.get("flips") or []:
            g = flip.get("groups") or []
            if len(g) < 2 or not flip.get("spread"):
                continue
            dist = (params.get(flip["parameter"]) or {}).get("distribution") or {}
            unit = dist.get("unit") or ""

            def x(val: float, dist=dist, unit=unit) -> str:
                if dist.get("kind") == "discrete":
                    vals = dist.get("values") or []
                    i = int(round(val))
                    return str(vals[i]) if 0 <= i < len(vals) else "?"
                text = lang.sig(val, 4)
                return f"{text}\u00a0{lang.unit(unit)}" if unit else text
            text += " " + lang.t("u_flip", param=_pname(flip["parameter"], lang),
                                 a=x(g[0]["from"]), b=x(g[0]["to"]),
                                 s0=lang.pct(g[0]["share_not_satisfied"], 0),
                                 c=x(g[-1]["from"]), d=x(g[-1]["to"]),
                                 s1=lang.pct(g[-1]["share_not_satisfied"], 0))
    items = [lang.t("u_driver", param=_pname(d["parameter"], lang), idx=_sig(lang, d["index"]),
                    lo=_sig(lang, d.get("low")), hi=_sig(lang, d.get("high")))
             for d in (v.get("drivers") or [])[:3] if _f(d.get("index")) is not None]
    if items:
        text += " " + lang.t("u_drivers", items="; ".join(items))
    return state, text


def _read_samples(folder: Path) -> list[dict]:
    with open(folder / SAMPLES, newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


def _panels(manifest: dict) -> list[str]:
    kinds = [k for k in manifest.get("criteria", {}) if k != "any"]
    deciding = [k for k in kinds if registry.decides_verdict(k)]
    rest = [k for k in kinds if k not in deciding]
    return (deciding + rest)[:MAX_PANELS]


def _fig_distributions(manifest: dict, rows: list[dict], kinds: list[str], lang: Lang
                       ) -> str | None:
    from matplotlib.figure import Figure

    from railforce.report.figures import to_data_uri

    prob = [r for r in rows if r.get("role") in ("A", "B")]
    kinds = [k for k in kinds if any(_f(r.get(f"{k}.value")) is not None
                                     or _infinite(r.get(f"{k}.value")) for r in prob)]
    if not kinds or not prob:
        return None
    n = len(kinds)
    cols = 2 if n > 1 else 1
    nrows = math.ceil(n / cols)
    height = 2.0 * nrows + 0.3
    fig = Figure(figsize=(6.7, height))
    fig.subplots_adjust(left=0.09, right=0.98, top=1 - 0.45 / height, bottom=0.35 / height,
                        hspace=0.9, wspace=0.25)
    axes = fig.subplots(nrows, cols, squeeze=False).ravel()
    for ax, kind in zip(axes, kinds, strict=False):
        vals = np.array([_f(r.get(f"{kind}.value")) for r in prob], dtype=float)
        finite = vals[np.isfinite(vals)]
        limit = manifest["criteria"][kind].get("limit")
        lim = _f(limit if not isinstance(limit, dict) else limit.get("q50"))
        if finite.size:
            ax.hist(finite, bins=min(20, max(5, finite.size // 2)), color="#4c72b0")
        lifted = sum(1 for r in prob if _infinite(r.get(f"{kind}.value")))
        if lifted:  # a lifted wheel's Y/Q, +inf: not a bar, but never left out unsaid
            ax.text(0.98, 0.92, lang.t("u_inf_runs", n=lifted), transform=ax.transAxes,
                    ha="right", va="top", fontsize=6.5, color="#c44e52")
        if lim is not None:
            ax.axvline(lim, color="#c44e52", linestyle="--", linewidth=1.2)
        ax.set_title("\n".join(textwrap.wrap(_criterion(kind, lang), 48)), fontsize=7)
        ax.set_ylabel(lang.t("u_ax_count"), fontsize=7)
        ax.tick_params(labelsize=6.5)
    for ax in axes[n:]:
        ax.set_visible(False)
    return to_data_uri(fig, lang)


def _sobol_output(entry: dict) -> tuple[str, dict] | None:
    for name in ("not_satisfied", "margin"):
        res = (entry.get("sobol") or {}).get(name)
        if res and res.get("total") is not None:
            return name, res
    return None


def _fig_sensitivity(manifest: dict, kinds: list[str], lang: Lang) -> tuple[str, str] | None:
    from matplotlib.figure import Figure

    from railforce.report.figures import to_data_uri

    items = [(k, _sobol_output(manifest["criteria"][k])) for k in kinds]
    items = [(k, s) for k, s in items if s is not None][:3]  # the deciding criteria first
    if not items:
        return None
    params = [p["key"] for p in manifest["parameters"]]
    labels = [_pname(k, lang) for k in params]
    d = len(params)
    n = len(items)
    height = (0.16 * d + 0.75) * n + 0.3
    fig = Figure(figsize=(6.7, height))
    fig.subplots_adjust(left=0.42, right=0.98, top=1 - 0.3 / height, bottom=0.35 / height,
                        hspace=0.55)
    axes = fig.subplots(n, 1, squeeze=False)[:, 0]
    outputs = set()
    for ax, (kind, (name, res)) in zip(axes, items, strict=True):
        outputs.add(lang.t(f"u_out_{name}"))
        y = np.arange(d)
        for off, key, color, lab in ((-0.18, "first", "#8c8c8c", "S1"),
                                     (0.18, "total", "#4c72b0", "S_T")):
            vals = np.array([_f(x) or 0.0 for x in res[key]])
            low = np.array([_f(x) if _f(x) is not None else v
                            for x, v in zip(res[f"{key}_low"], vals, strict=True)])
            high = np.array([_f(x) if _f(x) is not None else v
                             for x, v in zip(res[f"{key}_high"], vals, strict=True)])
            ax.barh(y + off, vals, height=0.34, color=color, label=lab,
                    xerr=np.vstack([np.maximum(vals - low, 0), np.maximum(high - vals, 0)]),
                    error_kw={"elinewidth": 0.7, "capsize": 1.5})
        # the names as text, not tick labels: the report's decimal-comma formatter replaces
        # the tick labels of every axis (figures.to_data_uri)
        ax.set_yticks([])
        for yi, label in zip(y, labels, strict=True):
            ax.text(-0.01, yi, textwrap.shorten(label, 60, placeholder="…"), fontsize=6,
                    ha="right", va="center", transform=ax.get_yaxis_transform())
        ax.set_ylim(d - 0.5, -0.5)
        ax.axvline(0, color="black", linewidth=0.5)
        ax.set_title(textwrap.shorten(f"{_criterion(kind, lang)} — {lang.t(f'u_out_{name}')}",
                                      75, placeholder="…"), fontsize=7.5, loc="right")
        ax.tick_params(axis="x", labelsize=6.5)
        ax.legend(fontsize=6, loc="lower right")
    return to_data_uri(fig, lang), ", ".join(sorted(outputs))


def _fig_convergence(rows: list[dict], kinds: list[str], lang: Lang) -> str | None:
    from matplotlib.figure import Figure

    from railforce.report.figures import to_data_uri

    prob = [r for r in rows if r.get("role") in ("A", "B")]
    # the order of the design: A then B (a run's index), so that n counts samples as drawn
    prob.sort(key=lambda r: int(r.get("index") or 0))
    if len(prob) < 2 or not kinds:
        return None
    legend_rows = math.ceil(len(kinds) / 2)
    height = 3.6 + 0.16 * legend_rows + 0.3
    fig = Figure(figsize=(6.7, height))
    fig.subplots_adjust(left=0.11, right=0.98, top=1 - 0.15 / height,
                        bottom=(0.55 + 0.16 * legend_rows) / height, hspace=0.3)
    ax1, ax2 = fig.subplots(2, 1, sharex=True)
    n = np.arange(1, len(prob) + 1)
    for kind in kinds:
        bad = np.array([r.get(f"{kind}.state") != "satisfied" for r in prob], dtype=float)
        ax1.plot(n, np.cumsum(bad) / n, linewidth=1,
                 label=textwrap.shorten(_criterion(kind, lang), 55, placeholder="…"))
        m = np.array([_f(r.get(f"{kind}.margin")) for r in prob], dtype=float)
        med = [np.nanmedian(m[:i]) if np.isfinite(m[:i]).any() else np.nan
               for i in range(1, len(m) + 1)]
        ax2.plot(n, med, linewidth=1)
    ax1.set_ylabel(lang.t("u_ax_share"), fontsize=7)
    ax2.set_ylabel(lang.t("u_ax_margin"), fontsize=7)
    ax2.set_xlabel(lang.t("u_ax_samples"), fontsize=7)
    for ax in (ax1, ax2):
        ax.tick_params(labelsize=6.5)
    fig.legend(*ax1.get_legend_handles_labels(), loc="lower center", ncol=2, fontsize=6,
               frameon=False)
    return to_data_uri(fig, lang)


def build_context(folder: str | Path, lang: Lang, *, command: str, report_date,
                  case_file: str | None = None) -> dict:  # noqa: ARG001
    """Everything ``uncertainty.html.j2`` shows for a folder of ``railforce uncertainty``."""
    import railforce

    folder = Path(folder)
    data, sha = _read_manifest(folder / MANIFEST, "uncertainty")
    rows = _read_samples(folder)
    L = lang
    params = {p["key"]: p for p in data.get("parameters", [])}
    design = data.get("design", {})
    case = data.get("case", {}) or {}
    title = {
        "case": L.t("u_title", case=str(case.get("source", "?")), n=len(params)),
        "investigator": L.t("not_stated"), "date": L.date(report_date),
        "version": f"{data.get('railforce_version', '?')} / {railforce.__version__}",
        "sha256": sha, "folder": str(folder.resolve()), "vehicle": "", "notes": "",
        "hash_warning": None,
    }
    verdicts = []
    for kind, entry in data.get("criteria", {}).items():
        state, text = _verdict_text(kind, entry, params, L)
        verdicts.append({"state": state, "text": text, "main": kind == "any"})
    parameters = [{"name": _pname(k, L), "key": k,
                   "nominal": str(p.get("nominal")) if p.get("nominal") is not None else "–",
                   "range": _dist_text(p.get("distribution") or {}, L),
                   "reason": str(p.get("reason", "")),
                   "origin": L.t("u_origin_preset" if p.get("origin") == "preset"
                                 else "u_origin_case") + f" ({Path(str(p.get('file'))).name}:"
                   f"{p.get('line')})"} for k, p in params.items()]
    prob_rows = []
    for kind, entry in data.get("criteria", {}).items():
        p = entry["probability"]
        q = entry.get("value") or {}
        lim = entry.get("limit")
        prob_rows.append({
            "criterion": _criterion(kind, L),
            "counts": f"{p['satisfied']} / {p['violated']} / {p['undetermined']}",
            "p": f"{_pct(L, p.get('p_violated'))} [{_pct(L, p.get('ci_low'))}, "
                 f"{_pct(L, p.get('ci_high'))}]",
            "q": " / ".join(_sig(L, q.get(k)) for k in ("q05", "q50", "q95")) if q else "–",
            "limit": (_sig(L, lim) if not isinstance(lim, dict) else
                      f"{_sig(L, lim.get('q05'))}–{_sig(L, lim.get('q95'))}")
            if lim is not None else "–"})
    kinds = _panels(data)
    sens = _fig_sensitivity(data, kinds, L)
    n_prob = sum(r.get("role") in ("A", "B") for r in rows)
    return {
        "title": title, "sha_short": sha[:16], "report_warnings": [],
        "design": L.t("u_design", runs=design.get("runs"), method=design.get("method"),
                      seed=design.get("seed"), n=design.get("samples"),
                      sens=design.get("sensitivity"), prob=design.get("probability_runs")),
        "verdicts": verdicts, "parameters": parameters, "prob_rows": prob_rows,
        "fig_dist": _fig_distributions(data, rows, kinds, L),
        "fig_dist_caption": L.t("u_fig_dist", n=n_prob),
        "fig_sens": sens[0] if sens else None,
        "fig_sens_caption": (L.t("u_fig_sens", n=design.get("samples"), output=sens[1])
                             if sens else L.t("u_no_sobol", s=design.get("sensitivity"))),
        "fig_conv": _fig_convergence(rows, kinds, L),
        "appendix": {"command": command},
    }
