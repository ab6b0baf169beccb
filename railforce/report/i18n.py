"""Every fixed text of the report in English and Ukrainian, and numbers for each language.

:data:`TEXTS` maps a key to ``{"en": ..., "uk": ...}``; texts may carry ``{placeholders}``
filled in by :meth:`Lang.t`. A test checks that every key has both languages with the same
placeholders. Data from the case and the vehicle file (titles, sources, notes) are quoted as
written, in whatever language they were written in.

Numbers (:meth:`Lang.num`): English ``12,345.6``; Ukrainian ``12 345,6`` with a decimal comma
and a narrow no-break space (U+202F) between thousands (DSTU 3651 / ISO 80000-1 style). A
unit is separated by a no-break space (U+00A0), and so is the percent sign.
"""

from __future__ import annotations

import math
import string
from collections import ChainMap
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from datetime import date as _date

LANGUAGES = ("en", "uk")

NBSP = "\u00a0"      #: between a number and its unit
NNBSP = "\u202f"     #: thousands separator in Ukrainian
_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")

_FIXED_TEXTS: dict[str, dict[str, str]] = {
    # -- document ---------------------------------------------------------------------------
    "doc_title": {"en": "Dynamics of a rail vehicle: forces and safety criteria",
                  "uk": "Динаміка рейкового екіпажу: сили та критерії безпеки"},
    "doc_subtitle": {"en": "Calculation report produced by railforce",
                     "uk": "Розрахунковий звіт, створений програмою railforce"},
    "page": {"en": "page", "uk": "сторінка"},
    "of": {"en": "of", "uk": "з"},
    "case": {"en": "Case", "uk": "Розрахунковий випадок"},
    "investigator": {"en": "Investigator", "uk": "Виконавець"},
    "not_stated": {"en": "not stated", "uk": "не зазначено"},
    "report_date": {"en": "Date of the report", "uk": "Дата звіту"},
    "railforce_version": {"en": "railforce version (simulation / report)",
                          "uk": "Версія railforce (розрахунок / звіт)"},
    "case_sha256": {"en": "Case sha256", "uk": "sha256 розрахункового випадку"},
    "sha256_note": {
        "en": "The sha256 identifies the resolved case below (appendix A): the same case gives "
              "the same hash, any change of an input changes it.",
        "uk": "sha256 ідентифікує наведений нижче розрахунковий випадок у повному вигляді "
              "(додаток А): той самий випадок дає той самий хеш, будь-яка зміна вхідних даних "
              "його змінює."},
    "hash_mismatch": {
        "en": "WARNING: case.resolved.json hashes to {actual}, not to the sha256 recorded in "
              "summary.json: the files of this folder do not belong to the same run, or one "
              "was edited. This report cannot be relied on.",
        "uk": "УВАГА: sha256 файлу case.resolved.json дорівнює {actual}, а не значенню, "
              "записаному в summary.json: файли цієї теки не належать до одного розрахунку "
              "або один із них було змінено. На цей звіт не можна покладатися."},
    "result_folder": {"en": "Result folder", "uk": "Тека результатів"},
    # -- the folder's integrity (manifest.json, railforce.outputs; docs/report.md) ---------
    "integrity_modified": {
        "en": "WARNING: the files of this folder are not those railforce wrote: {problems}. This "
              "report was made with --allow-modified from the files as they are now: its numbers "
              "and its verdict are not shown to be those of the run and cannot be relied on.",
        "uk": "УВАГА: файли цієї теки не ті, що записала програма railforce: {problems}. Звіт "
              "складено з параметром --allow-modified за файлами в їхньому теперішньому вигляді: "
              "не доведено, що його числа та висновок є результатами розрахунку, і на них не "
              "можна покладатися."},
    "integrity_no_manifest": {
        "en": "WARNING: this folder has no manifest.json: it was written by railforce < 0.3 or "
              "edited, and nothing shows that its files are those railforce wrote. This report "
              "was made with --allow-modified and cannot be relied on as the record of a run.",
        "uk": "УВАГА: ця тека не має файлу manifest.json: її записала версія railforce, старша "
              "за 0.3, або її було змінено, і ніщо не підтверджує, що її файли — ті, що записала "
              "програма railforce. Звіт складено з параметром --allow-modified; на нього не "
              "можна покладатися як на запис розрахунку."},
    "integrity_inconsistent": {
        "en": "WARNING: the stored data do not agree with each other: {problems}. This report "
              "cannot be relied on.",
        "uk": "УВАГА: збережені дані не узгоджуються між собою: {problems}. На цей звіт не можна "
              "покладатися."},
    "integrity_file_modified": {
        "en": "{file} was written with sha256 {expected} and {expected_bytes} bytes and now has "
              "sha256 {found} and {found_bytes} bytes",
        "uk": "файл {file} записано з sha256 {expected} і розміром {expected_bytes} байт, а тепер "
              "він має sha256 {found} і {found_bytes} байт"},
    "integrity_file_missing": {
        "en": "{file} (sha256 {expected}, {expected_bytes} bytes) is missing",
        "uk": "файл {file} (sha256 {expected}, {expected_bytes} байт) відсутній"},
    "integrity_file_not_covered": {
        "en": "{file} is not in manifest.json (added or replaced after railforce wrote the folder)",
        "uk": "файлу {file} немає в manifest.json (його додано або замінено після запису теки)"},
    "integrity_file_other": {
        "en": "{file}: {message}",
        "uk": "файл {file}: {message}"},
    "stored_rows": {
        "en": "histories.csv holds {n} rows in the evaluated stretch (t = {t0} to {t1} s), "
              "summary.json counts {m} (its last row is at t = {last} s)",
        "uk": "histories.csv містить {n} рядків на оцінюваній ділянці (t = від {t0} до {t1} с), "
              "а summary.json враховує {m} (останній рядок — при t = {last} с)"},
    "stored_no_row_first": {
        "en": "histories.csv has no row at t = {t} s, where summary.json starts the evaluated "
              "stretch",
        "uk": "histories.csv не має рядка при t = {t} с, де за summary.json починається "
              "оцінювана ділянка"},
    "stored_no_row_last": {
        "en": "histories.csv has no row at t = {t} s, where summary.json ends the evaluated "
              "stretch",
        "uk": "histories.csv не має рядка при t = {t} с, де за summary.json закінчується "
              "оцінювана ділянка"},
    "m_consistency_ok": {
        "en": "histories.csv holds the {n} samples of the evaluated stretch that summary.json "
              "counts, from t = {t0} to {t1} s, and every file of the folder is as railforce "
              "wrote it (manifest.json records the sha256 and size of each; checked for this "
              "report).",
        "uk": "histories.csv містить {n} відліків оцінюваної ділянки, які враховує summary.json, "
              "від t = {t0} до {t1} с, і кожен файл теки такий, яким його записала програма "
              "railforce (manifest.json містить sha256 і розмір кожного; перевірено для цього "
              "звіту)."},
    "m_consistency_bad": {
        "en": "Consistency of the stored data: NOT established. {reasons} Comparing the "
              "formula maxima of histories.csv with summary.json cannot reveal an edit of the "
              "other values, so no comparison made for this report can vouch for these files.",
        "uk": "Узгодженість збережених даних: НЕ встановлено. {reasons} Порівняння максимумів "
              "за формулами з histories.csv із summary.json не виявляє змін інших значень, тож "
              "жодне порівняння в цьому звіті не може засвідчити ці файли."},
    "m_consistency_changed": {
        "en": "Changed since railforce wrote them: {files} (first page).",
        "uk": "Змінено після запису програмою railforce: {files} (перша сторінка)."},
    "m_consistency_no_manifest": {
        "en": "The folder has no manifest.json: nothing shows that its files are those railforce "
              "wrote.",
        "uk": "Тека не має файлу manifest.json: ніщо не підтверджує, що її файли — ті, що "
              "записала програма railforce."},
    "m_consistency_rows": {
        "en": "The stored data disagree: {problems}.",
        "uk": "Збережені дані не узгоджуються: {problems}."},
    "vehicle": {"en": "Vehicle", "uk": "Екіпаж"},
    "notes": {"en": "Notes of the case file", "uk": "Примітки файлу розрахункового випадку"},
    "contents": {"en": "Contents", "uk": "Зміст"},
    # -- sections ---------------------------------------------------------------------------
    "sec_verdict": {"en": "1. The answer: verdict of the safety criteria",
                    "uk": "1. Відповідь: висновок за критеріями безпеки"},
    "sec_inputs": {"en": "2. Inputs", "uk": "2. Вхідні дані"},
    "sec_model": {"en": "3. Model and assumptions", "uk": "3. Модель і допущення"},
    "sec_results": {"en": "4. Results", "uk": "4. Результати"},
    "sec_formulas": {"en": "5. Directing force: the formulas compared",
                     "uk": "5. Направляюча сила: порівняння формул"},
    "sec_appendix": {"en": "Appendices", "uk": "Додатки"},
    "app_case": {"en": "A. The resolved case file (case.resolved.json)",
                 "uk": "А. Розрахунковий випадок у повному вигляді (case.resolved.json)"},
    "app_all": {"en": "B. Every criterion, every wheel and axle",
                "uk": "Б. Усі критерії для кожного колеса та кожної осі"},
    "app_messages": {"en": "C. Messages of the simulation, as written",
                     "uk": "В. Повідомлення розрахунку (мовою оригіналу)"},
    "app_reproduce": {"en": "D. How to reproduce this report",
                      "uk": "Г. Як відтворити цей звіт"},
    "app_versions": {"en": "E. Versions", "uk": "Д. Версії програмного забезпечення"},
    # -- verdict ----------------------------------------------------------------------------
    "overall_pass": {"en": "All {n} criteria are satisfied.",
                     "uk": "Усі критерії виконано (кількість критеріїв: {n})."},
    "overall_fail": {"en": "{k} of {n} criteria are VIOLATED: {names}.",
                     "uk": "{k} з {n} критеріїв НЕ ВИКОНАНО: {names}."},
    "overall_informative": {
        "en": "{k} of the {n} informative criteria (which do not decide the verdict) are "
              "exceeded or open: {names}.",
        "uk": "{k} з {n} інформативних критеріїв (вони не визначають висновок) перевищено "
              "або не визначено: {names}."},
    "overall_unconfirmed": {
        "en": "{k} of the {n} verdicts rest on a limit or rule whose source is UNCONFIRMED "
              "(marked below); they are indications, not findings.",
        "uk": "{k} з {n} висновків ґрунтуються на граничному значенні або правилі, джерело "
              "якого НЕ ПІДТВЕРДЖЕНО (позначено нижче); це орієнтовні, а не остаточні "
              "висновки."},
    "overall_creep": {
        "en": "{k} of the {n} verdicts rest on creep forces above the friction limit under a "
              "linear creep law without saturation (see the warnings); check them with a "
              "saturated law before relying on them.",
        "uk": "{k} з {n} висновків ґрунтуються на силах крипу понад граничну силу тертя за "
              "лінійного закону крипу без насичення (див. попередження); перш ніж на них "
              "спиратися, їх слід перевірити із законом з насиченням."},
    "no_criteria": {"en": "No criterion was evaluated: {note}",
                    "uk": "Жоден критерій не оцінювався: {note}"},
    "no_criteria_static": {
        "en": "No criterion was evaluated: at zero speed their EN 14363 processing over track "
              "distance does not apply; the forces are the static ones.",
        "uk": "Жоден критерій не оцінювався: за нульової швидкості їх обробка за EN 14363 за "
              "відстанню вздовж колії не застосовна; сили — статичні."},
    "verdict_table_note": {
        "en": "Each row is the governing wheel or axle of one criterion (the smallest margin); "
              "appendix B lists every wheel and axle. Margin: (limit − value) / limit, or "
              "(value − limit) / limit for a lower limit; negative means violated.",
        "uk": "Кожен рядок — визначальне колесо або вісь одного критерію (найменший запас); у "
              "додатку Б наведено всі колеса та осі. Запас: (границя − значення) / границя, для "
              "нижньої границі (значення − границя) / границя; від’ємний запас означає, що "
              "критерій не виконано."},
    "col_criterion": {"en": "criterion", "uk": "критерій"},
    "col_where": {"en": "wheelset / wheel", "uk": "колісна пара / колесо"},
    "col_value": {"en": "value", "uk": "значення"},
    "col_limit": {"en": "limit", "uk": "границя"},
    "col_margin": {"en": "margin", "uk": "запас"},
    "col_result": {"en": "result", "uk": "результат"},
    "col_source": {"en": "source of the limit and rule", "uk": "джерело границі та правила"},
    "passed": {"en": "pass", "uk": "виконано"},
    "failed": {"en": "FAIL", "uk": "НЕ ВИКОНАНО"},
    "confirmed": {"en": "confirmed", "uk": "підтверджено"},
    "unconfirmed": {"en": "UNCONFIRMED", "uk": "НЕ ПІДТВЕРДЖЕНО"},
    "sentences": {"en": "In words", "uk": "Словами"},
    "s_upper": {
        "en": "{criterion}, {where}: {value} against an upper limit of {limit}.",
        "uk": "{criterion}, {where}: {value} при верхній границі {limit}."},
    "s_lower": {
        "en": "{criterion}, {where}: {value} against a lower limit of {limit}.",
        "uk": "{criterion}, {where}: {value} при нижній границі {limit}."},
    "s_pass": {"en": "The criterion is satisfied with a margin of {margin}.",
               "uk": "Критерій виконано із запасом {margin}."},
    "s_fail": {"en": "The criterion is VIOLATED: the limit is exceeded by {margin}.",
               "uk": "Критерій НЕ ВИКОНАНО: границю перевищено на {margin}."},
    "s_fail_lower": {"en": "The criterion is VIOLATED: the value falls short of the lower "
                           "limit by {margin}.",
                     "uk": "Критерій НЕ ВИКОНАНО: значення нижче за нижню границю на "
                           "{margin}."},
    "s_lift": {"en": "The criterion is VIOLATED: the wheel lifted off its rail (Q ≤ 0).",
               "uk": "Критерій НЕ ВИКОНАНО: колесо відірвалося від рейки (Q ≤ 0)."},
    "s_confirmed": {"en": "Its sources are confirmed: {sources}.",
                    "uk": "Його джерела підтверджено: {sources}."},
    "s_unconfirmed": {
        "en": "UNCONFIRMED: it rests on a source not checked against the original: {sources}.",
        "uk": "НЕ ПІДТВЕРДЖЕНО: критерій ґрунтується на джерелі, не перевіреному за "
              "оригіналом: {sources}."},
    "where_wheel": {"en": "wheelset {ws}, {side} wheel", "uk": "колісна пара {ws}, {side} колесо"},
    "where_axle": {"en": "wheelset {ws}", "uk": "колісна пара {ws}"},
    "where_flanging": {"en": "wheelset {ws}, flanging wheel",
                       "uk": "колісна пара {ws}, набігаюче колесо"},
    "left": {"en": "left", "uk": "ліве"},
    "right": {"en": "right", "uk": "праве"},
    # validity
    "validity_title": {"en": "Range of validity of the model", "uk": "Межі застосовності моделі"},
    "validity_ok": {
        "en": "No event was detected that takes the model out of its range (wheel lift, wheel "
              "climb, flange overrun).",
        "uk": "Не виявлено подій, що виводять модель за межі її застосовності (відрив колеса, "
              "вкочування гребеня на рейку, перехід гребеня через головку рейки)."},
    "validity_unknown": {
        "en": "This result folder records no check of the range of validity (wheel lift, "
              "wheel climb); see the minimum wheel loads in section 4.",
        "uk": "Ця тека результатів не містить перевірки меж застосовності (відрив колеса, "
              "вкочування гребеня на рейку); див. мінімальні навантаження від коліс у розділі 4."},
    "validity_events": {
        "en": "The small-displacement model is NOT valid beyond the first event below; results "
              "after it do not describe what happened.",
        "uk": "Модель малих переміщень НЕ застосовна після першої з наведених нижче подій; "
              "результати після неї не описують того, що відбулося."},
    "event_wheel_lift": {"en": "wheel lift (tread load Q ≤ 0)",
                         "uk": "відрив колеса (навантаження на поверхню кочення Q ≤ 0)"},
    "event_wheel_climb": {"en": "wheel climb (Y/Q above Nadal's limit with the flange in "
                                "contact)",
                          "uk": "вкочування гребеня на рейку (Y/Q перевищує границю Надаля за "
                                "контакту гребеня з рейкою)"},
    "event_flange_overrun": {"en": "flange overrun (outward beyond clearance + flange height)",
                             "uk": "перехід гребеня через головку рейки (зміщення назовні понад "
                                   "суму зазору та висоти гребеня)"},
    "event_rail_deflection": {
        "en": "rail pushed aside (the flange deflected the rail head laterally by more than "
              "16 mm: the gauge widened beyond the model's range)",
        "uk": "відтиснення рейки (гребінь змістив головку рейки вбік більш ніж на 16 мм: "
              "ширина колії збільшилася понад межі застосовності моделі)"},
    # contact.model: climb: the wheel derailed in the simulation (a result, and a violation)
    "event_derailed": {"en": "derailment (the wheel left its rail)",
                       "uk": "схід колеса з рейки"},
    "event_derailed_flange_climb": {
        "en": "derailment by flange climb (the flange tip passed its rail's crown)",
        "uk": "схід з рейки вкочуванням гребеня (вершина гребеня перейшла верх головки "
              "рейки)"},
    "event_derailed_wheel_drop": {
        "en": "derailment by wheel drop (the wheel fell off its rail into the track)",
        "uk": "схід з рейки провалом колеса (колесо впало з рейки всередину колії)"},
    "event_at": {"en": "{what} at x = {x}, t = {t}, {where}",
                 "uk": "{what} при x = {x}, t = {t}, {where}"},
    "warn_verdict_creep": {
        "en": "The verdicts of {names} rest on creep forces above the friction limit (up to "
              "{ratio} × μQ on the wheels concerned) under a linear creep law without "
              "saturation. Check them with a saturated law (contact.saturation: polach): a Y/Q "
              "verdict can change (docs/validation.md §1a).",
        "uk": "Висновки за критеріями {names} ґрунтуються на силах крипу понад граничну силу "
              "тертя (до {ratio} × μQ на відповідних колесах) за лінійного закону крипу без "
              "насичення. Їх слід перевірити із законом з насиченням (contact.saturation: "
              "polach): висновок за Y/Q може змінитися (docs/validation.md §1a)."},
    "warn_creep": {
        "en": "{where}: {law} gives a creep force of up to {ratio} × μQ (μ = {mu}). No "
              "saturation is applied (contact.saturation: none): creep forces above the "
              "friction limit are not physical.",
        "uk": "{where}: {law} дає силу крипу до {ratio} × μQ (μ = {mu}). Насичення не застосовано "
              "(contact.saturation: none): сили крипу понад граничну силу тертя не є фізичними."},
    "warn_creep_saturated": {
        "en": "{where}: the creep force reached {ratio} × μQ (μ = {mu}) although the {sat} "
              "saturation keeps it at or below μQ: the stored result is inconsistent.",
        "uk": "{where}: сила крипу досягла {ratio} × μQ (μ = {mu}), хоча насичення {sat} утримує "
              "її на рівні μQ або нижче: збережений результат суперечливий."},
    "warn_she": {
        "en": "The creep forces are saturated by the Shen–Hedrick–Elkins formula, which is "
              "UNCONFIRMED (not checked against the original paper, section 3): the results "
              "that depend on the saturated creep forces are indications.",
        "uk": "Сили крипу обмежено насиченням за формулою Шена–Хедріка–Елкінса, яку НЕ "
              "ПІДТВЕРДЖЕНО (не перевірено за першоджерелом, розділ 3): результати, що "
              "залежать від насичених сил крипу, є орієнтовними."},
    "law_short_paper": {"en": "the paper's linear creep law (6), (7)",
                        "uk": "лінійний закон крипу статті (6), (7)"},
    "law_short_kalker": {"en": "Kalker's linear creep law",
                         "uk": "лінійний закон крипу Калкера"},
    "sat_short_shen-hedrick-elkins": {"en": "Shen–Hedrick–Elkins",
                                      "uk": "за Шеном–Хедріком–Елкінсом"},
    "sat_short_polach": {"en": "Polach", "uk": "за Полахом"},
    "warn_lift": {"en": "{where}: the wheel load reached zero (wheel lift); the model is not "
                        "valid beyond it.",
                  "uk": "{where}: навантаження від колеса досягло нуля (відрив колеса); після "
                        "цього модель не застосовна."},
    "warn_accuracy": {
        "en": "Accuracy check FAILED: the peak forces change by {dev} with a tighter solver "
              "(tolerance {tol}).",
        "uk": "Перевірку точності НЕ ПРОЙДЕНО: пікові сили змінюються на {dev} у разі розрахунку "
              "з точнішими налаштуваннями розв’язувача (допуск {tol})."},
    "warnings_title": {"en": "Warnings", "uk": "Попередження"},
    # -- inputs -----------------------------------------------------------------------------
    "in_vehicle": {"en": "2.1 Vehicle parameters and their provenance",
                   "uk": "2.1 Параметри екіпажу та їх походження"},
    "in_vehicle_note": {
        "en": "Every parameter of the resolved vehicle, with the status and the source recorded "
              "in the vehicle file (sources quoted as written). Values in the unit they were "
              "written in. Preset: {preset}.",
        "uk": "Усі параметри екіпажу з їх статусом і джерелом, як їх записано у файлі екіпажу "
              "(джерела наведено мовою оригіналу). Значення — в одиницях, у яких їх записано. "
              "Набір параметрів: {preset}."},
    "overrides": {"en": "Overrides in the case file", "uk": "Параметри, змінені в розрахунковому "
                                                            "випадку"},
    "none": {"en": "none", "uk": "немає"},
    "col_parameter": {"en": "parameter", "uk": "параметр"},
    "col_status": {"en": "status", "uk": "статус"},
    "col_param_source": {"en": "source", "uk": "джерело"},
    "status_counts": {"en": "Status counts", "uk": "Кількість за статусом"},
    "status_paper": {"en": "paper", "uk": "стаття"},
    "status_assumed": {"en": "assumed", "uk": "прийнято"},
    "status_identified": {"en": "identified", "uk": "ідентифіковано"},
    "status_measured": {"en": "measured", "uk": "виміряно"},
    "status_standard": {"en": "standard", "uk": "стандарт"},
    "status_override": {"en": "override", "uk": "змінено"},
    "in_track": {"en": "2.2 Track and its irregularity", "uk": "2.2 Колія та її нерівності"},
    "gauge": {"en": "Track gauge", "uk": "Ширина колії"},
    "clearance": {"en": "Flange clearance, left / right", "uk": "Зазор між гребенем і рейкою, "
                                                                 "лівий / правий"},
    "rail_k": {"en": "Rail lateral stiffness (flange contact)",
               "uk": "Поперечна жорсткість рейки (контакт гребеня)"},
    "rail_c": {"en": "Rail lateral damping (flange contact)",
               "uk": "Поперечне демпфування рейки (контакт гребеня)"},
    "irr_table": {"en": "Irregularities as specified, Eq. (4), (5): "
                        "η = w(s) H sin(2π (s − start) / L + phase)",
                  "uk": "Нерівності, як їх задано, формули (4), (5): η = w(s) H sin(2π "
                        "(s − початок) / L + фаза)"},
    "irr_none": {"en": "Ideal track: no irregularity.", "uk": "Ідеальна колія: нерівностей немає."},
    "col_type": {"en": "type", "uk": "тип"},
    "col_plane": {"en": "plane", "uk": "площина"},
    "col_rail": {"en": "rail", "uk": "рейка"},
    "col_amplitude": {"en": "amplitude H", "uk": "амплітуда H"},
    "col_wavelength": {"en": "length L", "uk": "довжина L"},
    "col_phase": {"en": "phase", "uk": "фаза"},
    "col_start": {"en": "start", "uk": "початок"},
    "col_fade": {"en": "fade-in", "uk": "плавне наростання"},
    "col_length": {"en": "length", "uk": "протяжність"},
    "plane_lateral": {"en": "lateral (alignment)", "uk": "горизонтальна (у плані)"},
    "plane_vertical": {"en": "vertical (level)", "uk": "вертикальна (у профілі)"},
    "rail_left": {"en": "left", "uk": "ліва"},
    "rail_right": {"en": "right", "uk": "права"},
    "rail_both": {"en": "both", "uk": "обидві"},
    "type_sinusoid": {"en": "sinusoid", "uk": "синусоїда"},
    "unbounded": {"en": "no end", "uk": "необмежена"},
    "irr_applied": {
        "en": "What was applied: the rail positions under each wheelset, read from histories.csv "
              "(the column of the leading wheelset, shifted by each wheelset's distance behind "
              "it). Grey: the run-in, not evaluated.",
        "uk": "Що було фактично прикладено: положення рейок під кожною колісною парою за "
              "histories.csv (стовпець першої колісної пари, зсунутий на відстань кожної пари "
              "позаду неї). Сірим — перехідна ділянка, яка не оцінюється."},
    "applied_max": {"en": "Largest rail displacement applied: lateral {lat}, vertical {ver}.",
                    "uk": "Найбільше прикладене зміщення рейки: горизонтальне {lat}, "
                          "вертикальне {ver}."},
    "in_run": {"en": "2.3 Speed, distance and contact", "uk": "2.3 Швидкість, відстань і "
                                                              "контакт"},
    "speed": {"en": "Speed", "uk": "Швидкість руху"},
    "distance": {"en": "Distance run by the leading wheelset",
                 "uk": "Відстань, пройдена першою колісною парою"},
    "duration": {"en": "Simulated time", "uk": "Тривалість модельованого руху"},
    "evaluated_from": {"en": "Results count from (run-in and vehicle length excluded)",
                       "uk": "Результати враховуються від (без перехідної ділянки та довжини "
                             "екіпажу)"},
    "creep_law": {"en": "Creep law", "uk": "Закон крипу"},
    "creep_law_paper": {"en": "the paper's linear law (6), (7), K = γ √(R_k r) (18)",
                        "uk": "лінійний закон статті (6), (7), K = γ √(R_k r) (18)"},
    "creep_law_kalker": {
        "en": "Kalker's linear theory, f11 = G a b C11, f22 = G a b C22 on the Hertz contact "
              "ellipse (Kalker 1990, Appendix E, Table E3)",
        "uk": "лінійна теорія Калкера, f11 = G a b C11, f22 = G a b C22 на еліпсі контакту "
              "Герца (Kalker 1990, додаток E, таблиця E3)"},
    "creep_gamma": {"en": "γ of Eq. (18)", "uk": "γ у формулі (18)"},
    "kalker_reduction": {"en": "Reduction factor on Kalker's coefficients",
                         "uk": "Понижувальний множник до коефіцієнтів Калкера"},
    "kalker_reduction_text": {"en": "{value} (1: Kalker's full coefficients)",
                              "uk": "{value} (1 — повні коефіцієнти Калкера)"},
    "hertz_young": {"en": "Young's modulus E of wheel and rail steel",
                    "uk": "Модуль пружності (модуль Юнга) E сталі колеса та рейки"},
    "hertz_poisson": {"en": "Poisson's ratio ν of wheel and rail steel",
                      "uk": "Коефіцієнт Пуассона ν сталі колеса та рейки"},
    "hertz_rail_radius": {"en": "Transverse radius of the rail crown at the tread contact",
                          "uk": "Поперечний радіус головки рейки в зоні контакту з поверхнею "
                                "кочення"},
    "hertz_wheel_radius": {"en": "Transverse radius of the wheel tread",
                           "uk": "Поперечний радіус профілю поверхні кочення колеса"},
    "tread_conical": {"en": "none: conical tread (straight in section)",
                      "uk": "немає: конічна поверхня кочення (пряма в перерізі)"},
    "tread_hollow": {"en": "{value}: hollow (worn) tread",
                     "uk": "{value}: увігнута (зношена) поверхня кочення"},
    "prov_steel": {"en": "assumed: the usual value for steel",
                   "uk": "прийнято: типове значення для сталі"},
    "prov_crown": {
        "en": "the R65 crown radius, commonly quoted, not confirmed from the standard: "
              "UNCONFIRMED",
        "uk": "радіус головки рейки R65, який зазвичай наводять, за стандартом не підтверджено: "
              "НЕ ПІДТВЕРДЖЕНО"},
    "prov_case": {"en": "as given in the case file", "uk": "як задано в розрахунковому випадку"},
    "saturation": {"en": "Saturation of the creep force", "uk": "Насичення сили крипу"},
    "sat_row_none": {
        "en": "none: the linear law as it is; creep forces above μ Q are flagged",
        "uk": "немає: лінійний закон без обмеження; сили крипу понад μ Q позначаються"},
    "sat_row_shen-hedrick-elkins": {
        "en": "Shen–Hedrick–Elkins (Proc. 8th IAVSD Symposium, 1983), on the resultant creep "
              "force; formula UNCONFIRMED",
        "uk": "за Шеном–Хедріком–Елкінсом (Proc. 8th IAVSD Symposium, 1983), для рівнодійної "
              "сили крипу; формулу НЕ ПІДТВЕРДЖЕНО"},
    "sat_row_polach": {
        "en": "Polach (Vehicle System Dynamics 33 (suppl.), 1999, 728–739), on the resultant "
              "creep force; formula confirmed",
        "uk": "за Полахом (Vehicle System Dynamics 33 (suppl.), 1999, 728–739), для "
              "рівнодійної сили крипу; формулу підтверджено"},
    "mu_tread": {"en": "Friction coefficient on the tread", "uk": "Коефіцієнт тертя по "
                                                                  "поверхні кочення"},
    "mu_flange": {"en": "Friction coefficient on the flange", "uk": "Коефіцієнт тертя по "
                                                                    "гребеню"},
    "crit_settings": {"en": "Criteria settings", "uk": "Налаштування критеріїв"},
    "derailment_limit": {"en": "Y/Q limit", "uk": "Границя Y/Q"},
    "limit_nadal": {"en": "Nadal, (tan β − μ) / (1 + μ tan β) = {value} (β = {beta}, μ = {mu})",
                    "uk": "за Надалем, (tg β − μ) / (1 + μ tg β) = {value} (β = {beta}, "
                          "μ = {mu})"},
    "limit_fixed": {"en": "fixed {value} ({source})", "uk": "фіксована {value} ({source})"},
    "limit_en14363": {"en": "by the curve radius where the wheelset is: 0.8 on straight track "
                            "and for R ≥ 250 m, 1.2 for R < 250 m (EN 14363:2016, unconfirmed)",
                      "uk": "за радіусом кривої під колісною парою: 0,8 на прямій і при "
                            "R ≥ 250 м, 1,2 при R < 250 м (EN 14363:2016, не підтверджено)"},
    "vehicle_class": {"en": "Vehicle class (Prud'homme α)", "uk": "Клас екіпажу (α за Прюдомом)"},
    "class_passenger": {"en": "passenger (α = 1.0)", "uk": "пасажирський (α = 1,0)"},
    "class_freight": {"en": "freight (α = 0.85)", "uk": "вантажний (α = 0,85)"},
    "unloading_limit": {"en": "Wheel unloading limit ΔQ/Q0", "uk": "Границя розвантаження "
                                                                  "ΔQ/Q0"},
    "overturning_limit": {"en": "Overturning limit, quasi-static (ΔQ/Q0)2m",
                          "uk": "Границя перекидання, квазістатичне (ΔQ/Q0)2м"},
    "stability_limit": {"en": "Stability coefficient limit", "uk": "Границя коефіцієнта запасу "
                                                                  "стійкості"},
    "processing": {"en": "Processing (EN 14363)", "uk": "Обробка (EN 14363)"},
    "processing_text": {"en": "low-pass {cutoff}, sliding mean over {window} every {step}",
                        "uk": "фільтр нижніх частот {cutoff}, ковзне середнє на базі {window} з "
                              "кроком {step}"},
    # -- model ------------------------------------------------------------------------------
    "m_scope_t": {"en": "Scope", "uk": "Область застосування"},
    "m_scope": {
        "en": "A rail vehicle (car body, bogie frames, wheelsets: rigid bodies) running at "
              "constant speed on straight track; small motions about its static state, linear "
              "suspension, nonlinear wheel–rail contact with the flange clearance.",
        "uk": "Рейковий екіпаж (кузов, рами візків, колісні пари — тверді тіла), що рухається "
              "зі сталою швидкістю прямою ділянкою колії; малі переміщення відносно статичного "
              "стану, лінійне ресорне підвішування, нелінійний контакт колеса з рейкою із "
              "зазором між гребенем і рейкою."},
    "m_dof_t": {"en": "Degrees of freedom", "uk": "Ступені вільності"},
    "m_dof": {
        "en": "Car body and bogie frames: y, z, roll φ, pitch θ, yaw ψ (x is fixed by the "
              "constant speed). Wheelsets: y and ψ; their z and φ are prescribed by the level "
              "of their two rails, z = (z_L + z_R)/2, φ = (z_L − z_R)/(2S); the spin is not a "
              "suspension coordinate. This vehicle: {n} second-order equations ({names}). The "
              "paper's model has 38; the difference is wheelset vertical, roll and spin and the "
              "longitudinal motions, treated kinematically or left out.",
        "uk": "Кузов і рами візків: y, z, бокова хитавиця φ, галопування θ, виляння ψ (x "
              "визначено сталою швидкістю). Колісні пари: y та ψ; їхні z та φ задано рівнем обох "
              "рейок під ними, z = (z_L + z_R)/2, φ = (z_L − z_R)/(2S); обертання колеса не є "
              "координатою підвішування. Для цього екіпажу кількість рівнянь другого порядку — "
              "{n} ({names}). Модель статті має 38; різниця — вертикальні переміщення, бокова "
              "хитавиця й обертання колісних пар та поздовжні рухи, що враховані кінематично або "
              "не розглядаються."},
    "m_eq_t": {"en": "Equations of motion", "uk": "Рівняння руху"},
    "m_eq": {
        "en": "M q'' + C q' + K q = F_contact(q, q', t) + F_track(t), perturbations about the "
              "static state. M, C, K are assembled from the suspension elements (small-angle "
              "kinematics) and include the geometric stiffness of the static preloads. Each "
              "wheelset i, d_i behind the leading one, is at track position s = v t − d_i. The "
              "sinusoids (4), (5) are switched on with a raised-cosine fade-in, so that no "
              "start-up jump excites the model.",
        "uk": "M q'' + C q' + K q = F_контакт(q, q', t) + F_колія(t), збурення відносно "
              "статичного стану. M, C, K складено з елементів підвішування (кінематика малих "
              "кутів) з урахуванням геометричної жорсткості статичних зусиль. Колісна пара i, "
              "розташована на відстані d_i позаду першої, перебуває в точці колії s = v t − d_i. "
              "Синусоїди (4), (5) вмикаються з плавним наростанням (піднятий косинус), щоб "
              "стрибок на початку не збуджував модель."},
    "m_contact_t": {"en": "Wheel–rail contact and creep law", "uk": "Контакт колеса з рейкою та "
                                                                  "закон крипу"},
    "m_contact": {
        "en": "Rolling-radius increments (14)–(17): piecewise-linear profile, tread conicity "
              "n_2 = {n2} inside the clearance, flange-side conicity n_1 = {n1} beyond it; "
              "railforce reads n_2^I in (14) as the current conicity. Deviation from the paper: "
              "the corner is rounded over 2 mm, so that the contact angle is continuous.",
        "uk": "Прирости радіусів кочення (14)–(17): кусково-лінійний профіль, конусність поверхні "
              "кочення n_2 = {n2} у межах зазору, конусність з боку гребеня n_1 = {n1} поза ним; "
              "n_2^I у (14) railforce тлумачить як поточну конусність. Відхилення від статті: "
              "злам профілю заокруглено на ділянці 2 мм, щоб кут контакту був неперервним."},
    "m_forces_paper": {
        "en": "Creep law: the paper's linear law, creep forces F_x = K v_x / v, "
              "F_y = K v_y / v (6), (7) with the slip speeds (8)–(13) and K by (18), the same "
              "longitudinally and laterally.",
        "uk": "Закон крипу: лінійний закон статті, сили крипу F_x = K v_x / v, "
              "F_y = K v_y / v (6), (7) зі швидкостями ковзання (8)–(13) та K за (18), "
              "однаковим у поздовжньому та поперечному напрямках."},
    "m_forces_kalker": {
        "en": "Creep law: Kalker's linear theory, creep forces F_x = f11 v_x / v, "
              "F_y = f22 v_y / v: the form of (6), (7) with the slip speeds (8)–(13), Kalker's "
              "coefficients f11 (longitudinal) and f22 (lateral) taking the place of the "
              "paper's single K of (18).",
        "uk": "Закон крипу: лінійна теорія Калкера, сили крипу F_x = f11 v_x / v, "
              "F_y = f22 v_y / v — вигляд (6), (7) зі швидкостями ковзання (8)–(13), де "
              "коефіцієнти Калкера f11 (поздовжній) та f22 (поперечний) замінюють єдиний "
              "коефіцієнт K статті за (18)."},
    "m_spin": {
        "en": "Spin creep is not modelled by either creep law (the paper's model has no spin "
              "term either).",
        "uk": "Спін-крип не моделюється жодним із законів крипу (модель статті також не має "
              "складової спіну)."},
    "m_spin_flange": {
        "en": "Spin creep is modelled at the flange contact only: its creep forces are Kalker's "
              "FASTSIM (J. J. Kalker, A fast algorithm for the simplified theory of rolling "
              "contact, Vehicle System Dynamics 11, 1982) on the flange's own Hertz ellipse "
              "with the spin of its steep contact angle, tabulated per wheel and flange "
              "friction (docs/model.md §4.2); the tread's creep has no spin term.",
        "uk": "Спін-крип моделюється лише в контакті гребеня: його сили крипу — FASTSIM "
              "Калкера (J. J. Kalker, A fast algorithm for the simplified theory of rolling "
              "contact, Vehicle System Dynamics 11, 1982) на власному еліпсі Герца гребеня зі "
              "спіном його крутого кута контакту, протабульований для кожного колеса й тертя "
              "на гребені (docs/model.md §4.2); крип на поверхні кочення без складової спіну."},
    "m_kalker": {
        "en": "Kalker's coefficients (J. J. Kalker, Three-dimensional elastic bodies in rolling "
              "contact, Kluwer, 1990, Appendix E, Table E3; confirmed): f11 = G a b C11, "
              "f22 = G a b C22 on the Hertz contact ellipse of each wheel under its "
              "instantaneous tread load Q (K. L. Johnson, Contact Mechanics, 1985, §4.2), so "
              "that a b, f11 and f22 grow as Q^(2/3). At the mean static tread load Q = {q}: "
              "semi-axes a = {a} (rolling direction) and b = {b} (lateral), a/b = {ab}, "
              "maximum pressure p0 = {p0}; with E = {e}, ν = {nu}, G = {g}: C11 = {c11}, "
              "C22 = {c22} (interpolated in Table E3 at a/b and ν); with the reduction factor "
              "{red}: f11 = {f11}, f22 = {f22}. For comparison, the paper's (18) with "
              "γ = {gamma} (R_k in kN and r in m giving K in kN; r = {r}) would give K = {k} at "
              "that load: f11 / K = {r11}, f22 / K = {r22}.",
        "uk": "Коефіцієнти Калкера (J. J. Kalker, Three-dimensional elastic bodies in rolling "
              "contact, Kluwer, 1990, додаток E, таблиця E3; підтверджено): f11 = G a b C11, "
              "f22 = G a b C22 на еліпсі контакту Герца кожного колеса за його миттєвого "
              "навантаження на поверхню кочення Q (K. L. Johnson, Contact Mechanics, 1985, §4.2), "
              "тож a b, f11 та f22 зростають як Q^(2/3). За середнього статичного навантаження на "
              "поверхню кочення Q = {q}: півосі a = {a} (у напрямку кочення) та b = {b} "
              "(поперечна), a/b = {ab}, максимальний тиск p0 = {p0}; при E = {e}, ν = {nu}, "
              "G = {g}: C11 = {c11}, C22 = {c22} (інтерпольовано в таблиці E3 за a/b та ν); з "
              "понижувальним множником {red}: f11 = {f11}, f22 = {f22}. Для порівняння: формула "
              "(18) статті з γ = {gamma} (R_k у кН та r у м дають K у кН; r = {r}) за цього "
              "навантаження дала б K = {k}: f11 / K = {r11}, f22 / K = {r22}."},
    "m_contact_recomputed": {
        "en": "The summary.json of this result folder has no contact block (an older railforce "
              "wrote it): the numbers of the creep law are recomputed from case.resolved.json.",
        "uk": "Файл summary.json цієї теки результатів не містить блоку contact (його записала "
              "старіша версія railforce): числа закону крипу перераховано з "
              "case.resolved.json."},
    "m_contact_unavailable": {
        "en": "The summary.json of this result folder records no contact block for its creep "
              "law (an older railforce wrote it): the creep coefficients at the static load "
              "are not shown, and the report does not recompute them ({error}).",
        "uk": "Файл summary.json цієї теки результатів не містить блоку contact для її закону "
              "крипу (його записала старіша версія railforce): коефіцієнти крипу за статичного "
              "навантаження не наведено, і звіт їх не перераховує ({error})."},
    "m_sat_none": {
        "en": "Saturation: none (contact.saturation: none), the linear law is used as it is, "
              "without a friction limit; where the resultant √(F_x² + F_y²) exceeds μ Q "
              "(μ = {mu}) the creep force is not physical, and the results flag it (warnings "
              "in section 1, column creep / μQ in 4.2).",
        "uk": "Насичення: немає (contact.saturation: none), лінійний закон застосовано без "
              "обмеження силою тертя; де рівнодійна √(F_x² + F_y²) перевищує μ Q (μ = {mu}), "
              "сила крипу не є фізичною, і результати це позначають (попередження в "
              "розділі 1, стовпець «крип / μQ» у 4.2)."},
    "m_sat_shen-hedrick-elkins": {
        "en": "Saturation: Shen–Hedrick–Elkins (Z. Y. Shen, J. K. Hedrick, J. A. Elkins, Proc. "
              "8th IAVSD Symposium, 1983, 591–605), applied to the resultant of the "
              "longitudinal and lateral creep forces: with u = |F_lin| / (μ Q), F_lin the "
              "resultant of the linear law, F = μ Q (u − u²/3 + u³/27) for u < 3 and F = μ Q "
              "above (μ = {mu}). UNCONFIRMED: this formula is commonly quoted but has not been "
              "checked against the original paper; the saturated creep "
              "forces, and the results that depend on them, are indications.",
        "uk": "Насичення за Шеном–Хедріком–Елкінсом (Z. Y. Shen, J. K. Hedrick, J. A. Elkins, "
              "Proc. 8th IAVSD Symposium, 1983, 591–605), застосоване до рівнодійної "
              "поздовжньої та поперечної сил крипу: при u = |F_лін| / (μ Q), де F_лін — "
              "рівнодійна за лінійним законом, F = μ Q (u − u²/3 + u³/27) для u < 3 і F = μ Q "
              "для більших u (μ = {mu}). НЕ ПІДТВЕРДЖЕНО: формулу часто цитують, але не "
              "перевірено за першоджерелом; насичені сили "
              "крипу та результати, що від них залежать, є орієнтовними."},
    "m_sat_polach": {
        "en": "Saturation: Polach (O. Polach, Vehicle System Dynamics 33 (suppl.), 1999, "
              "728–739; formula confirmed), applied to the resultant of the longitudinal and "
              "lateral creep forces, without spin: F = (2 μ Q / π) (ε / (1 + ε²) + arctan ε), "
              "ε = π |F_lin| / (4 μ Q), F_lin the resultant of the linear law (μ = {mu}); at "
              "zero creep the slope is that of the linear law, the force approaches μ Q and "
              "never exceeds it.",
        "uk": "Насичення за Полахом (O. Polach, Vehicle System Dynamics 33 (suppl.), 1999, "
              "728–739; формулу підтверджено), застосоване до рівнодійної поздовжньої та "
              "поперечної сил крипу, без спіну: F = (2 μ Q / π) (ε / (1 + ε²) + arctg ε), "
              "ε = π |F_лін| / (4 μ Q), де F_лін — рівнодійна за лінійним законом (μ = {mu}); "
              "за нульового крипу нахил такий самий, як у лінійного закону, сила наближається "
              "до μ Q, але ніколи не перевищує цього значення."},
    "m_units18": {
        "en": "Reading of the units of (18): K = γ √(R_k r) with R_k in kN and r in m gives K "
              "in kN. For this case: γ = {gamma}, R_k = {rk} (static tread load), r = {r}: "
              "K = {k}. R_k is the instantaneous tread load during the run.",
        "uk": "Тлумачення одиниць у (18): K = γ √(R_k r) при R_k у кН та r у м дає K у кН. Для "
              "цього випадку: γ = {gamma}, R_k = {rk} (статичне навантаження на поверхню "
              "кочення), r = {r}: K = {k}. Під час руху R_k — миттєве навантаження на поверхню "
              "кочення."},
    "m_flange": {
        "en": "Flange contact: once the outward displacement of a wheel exceeds its clearance "
              "the rail yields elastically ({k}, {c}). The horizontal force H pushes the wheel "
              "back; N = H / sin γ_1 (γ_1 = {g1}) is the simulated directing force; its "
              "vertical part H / tan γ_1 adds to that wheel's Q. Flange friction is not "
              "modelled. Wheel loads Q follow from each wheelset's vertical and roll "
              "equilibrium with its prescribed motion.",
        "uk": "Контакт гребеня: коли зміщення колеса назовні перевищує зазор, рейка пружно "
              "відтискається ({k}, {c}). Горизонтальна сила H відштовхує колесо назад; "
              "N = H / sin γ_1 (γ_1 = {g1}) — модельована направляюча сила; її вертикальна "
              "складова H / tg γ_1 додається до Q цього колеса. Тертя на гребені не моделюється. "
              "Навантаження від коліс Q визначаються з рівноваги кожної колісної пари у "
              "вертикальному напрямку та щодо поздовжньої осі з урахуванням заданого руху."},
    "m_flange_climb": {
        "en": "Flange contact, on the climb contact: the flange is a contact region of the "
              "profiles like the tread, found wherever the wheel's section meets its rail at "
              "every step, with its own angle, Hertz line load and creep forces (flange "
              "friction μ = {mu}); the rail head it presses is a mass of {m} on {k} and {c} to "
              "the ground. The wheelsets are free vertically and in roll, so the wheel loads Q "
              "are the contact's, and a wheel can rise on its flange to its tip; the criteria "
              "take the smallest flange contact angle of the case's wheels, {g1}.",
        "uk": "Контакт гребеня, у моделі вкочування: гребінь — така сама область контакту "
              "профілів, як і поверхня кочення, що знаходиться на кожному кроці там, де переріз "
              "колеса зустрічає рейку, зі своїм кутом, лінійним навантаженням Герца і силами "
              "крипу (тертя гребеня μ = {mu}); головка рейки, на яку він тисне, — маса {m} на "
              "{k} і {c} до основи. Колісні пари вільні вертикально та за креном, тож "
              "навантаження коліс Q дає контакт, і колесо може піднятися по гребеню до його "
              "вершини; критерії беруть найменший кут контакту гребеня коліс випадку, {g1}.",
    },
    "m_contact_climb": {
        "en": "Elastic contact on the wheel and rail profiles at every step (contact.model: "
              "climb; docs/climb.md section 7): every penetrated region of a wheel's section "
              "over its rail is a contact point (Hertz's line load, Hunt and Crossley's "
              "damping, FASTSIM's creep forces with spin); the run follows a wheel up its "
              "flange and off its rail and stops when it derails. The vehicle file's "
              "conicities are not used.",
        "uk": "Пружний контакт за профілями коліс і рейок на кожному кроці (contact.model: "
              "climb; docs/climb.md, розділ 7): кожна область проникнення перерізу колеса в "
              "рейку — точка контакту (лінійне навантаження Герца, демпфування Ханта й "
              "Кросслі, сили крипу FASTSIM зі спіном); розрахунок іде за колесом угору по "
              "гребеню й з рейки і зупиняється, коли воно сходить. Конусності з файлу екіпажа "
              "не використовуються.",
    },
    "m_flange_profile": {
        "en": "Flange contact, from the profiles: once a wheel's outward displacement reaches "
              "the point where its flange touches its rail (from the contact tables, not the "
              "case's nominal flange clearance), the rail head yields elastically ({k}, {c}). "
              "The horizontal force H pushes the wheel back; N = H / sin δ_f at the flange's "
              "own contact angle δ_f is the simulated directing force, its vertical part taken "
              "off the tread; the criteria take the smallest flange contact angle of the "
              "case's wheels, {g1}. The flange carries its own creep forces on its own Hertz "
              "ellipse, limited by the flange friction μ = {mu}. Wheel loads Q follow from each "
              "wheelset's vertical and roll equilibrium with its prescribed motion.",
        "uk": "Контакт гребеня, за профілями: коли зміщення колеса назовні досягає точки, де "
              "його гребінь торкається рейки (за таблицями контакту, а не за номінальним "
              "зазором випадку), головка рейки пружно відтискається ({k}, {c}). Горизонтальна "
              "сила H відштовхує колесо назад; N = H / sin δ_f за власного кута контакту "
              "гребеня δ_f — модельована направляюча сила, її вертикальна складова знімається "
              "з поверхні кочення; критерії беруть найменший кут контакту гребеня коліс "
              "випадку, {g1}. Гребінь має власні сили крипу на власному еліпсі Герца, обмежені "
              "тертям на гребені μ = {mu}. Навантаження від коліс Q визначаються з рівноваги "
              "кожної колісної пари у вертикальному напрямку та щодо поздовжньої осі з "
              "урахуванням заданого руху."},
    "m_kalker_profile": {
        "en": "With profile contact these are the values of the case's contact.hertz inputs "
              "(crown and tread radii) at the static load, for comparison only: the dynamics "
              "compute the Hertz ellipse and Kalker's coefficients at each tread and flange "
              "contact point from the profiles' curvatures (docs/model.md §4.2).",
        "uk": "За контакту за профілями це значення вхідних даних contact.hertz випадку "
              "(радіуси головки рейки та поверхні кочення) за статичного навантаження, лише "
              "для порівняння: розрахунок визначає еліпс Герца та коефіцієнти Калкера в кожній "
              "точці контакту поверхні кочення та гребеня за кривинами профілів "
              "(docs/model.md §4.2)."},
    "m_not_spin_tread": {
        "en": "spin creep on the tread (the tread's creep law has no spin term; at the flange "
              "it is modelled, see above)",
        "uk": "спін-крип на поверхні кочення (закон крипу поверхні кочення не має складової "
              "спіну; у контакті гребеня його враховано, див. вище)"},
    "m_scope_curved": {
        "en": "A rail vehicle (car body, bogie frames, wheelsets: rigid bodies) running at "
              "constant speed on the case's design geometry (tangents, transitions, circular "
              "curves with cant; the equations in a track-following frame, docs/model.md §5); "
              "small motions about its static state, linear suspension, nonlinear wheel–rail "
              "contact with the flange clearance.",
        "uk": "Рейковий екіпаж (кузов, рами візків, колісні пари — тверді тіла), що рухається "
              "зі сталою швидкістю проєктною геометрією колії випадку (прямі, перехідні криві, "
              "кругові криві з піднесенням зовнішньої рейки; рівняння — у системі координат, "
              "що слідує за колією, docs/model.md §5); малі переміщення відносно статичного "
              "стану, лінійне ресорне підвішування, нелінійний контакт колеса з рейкою із "
              "зазором між гребенем і рейкою."},
    "m_solver_t": {"en": "Solver and its accuracy", "uk": "Чисельне інтегрування та його "
                                                          "точність"},
    "m_solver_dopri5": {
        "en": "Dormand–Prince 5(4) with error control: rtol = {rtol}, atol = {atol}, largest "
              "step {max_step}, output every {out_step}; steps taken {steps}, rejected "
              "{rejected}, smallest step {min_step}; wall time {wall}. Steps are shortened to "
              "land on the output times (no interpolation); every step is checked for "
              "divergence.",
        "uk": "Метод Дормана–Прінса 5(4) з контролем похибки: rtol = {rtol}, atol = {atol}, "
              "найбільший крок {max_step}, виведення кожні {out_step}; виконано кроків {steps}, "
              "відхилено {rejected}, найменший крок {min_step}; тривалість обчислень {wall}. "
              "Кроки вкорочуються, щоб потрапляти на моменти виведення (без інтерполяції); кожен "
              "крок перевіряється на розбіжність."},
    "m_solver_rk4": {
        "en": "Classical Runge–Kutta (RK4) with a fixed step {step}, output every {out_step}; "
              "wall time {wall}. Its accuracy must be shown by step halving.",
        "uk": "Класичний метод Рунге–Кутти (RK4) зі сталим кроком {step}, виведення кожні "
              "{out_step}; тривалість обчислень {wall}. Його точність слід підтвердити поділом "
              "кроку навпіл."},
    "m_backend": {"en": "Computational core: {backend}; step control: {control}.",
                  "uk": "Обчислювальне ядро: {backend}; керування кроком: {control}."},
    "m_solver_other": {"en": "Method: {method}. {note}", "uk": "Метод: {method}. {note}"},
    "m_check_passed": {
        "en": "Accuracy check: the case was run again with a tighter solver ({ref}); the peak "
              "forces changed by at most {dev} (tolerance {tol}): passed.",
        "uk": "Перевірка точності: випадок перераховано з точнішими налаштуваннями ({ref}); "
              "пікові сили змінилися не більше ніж на {dev} (допуск {tol}): пройдено."},
    "m_check_failed": {
        "en": "Accuracy check: the case was run again with a tighter solver ({ref}); the peak "
              "forces changed by {dev}, more than the tolerance {tol}: FAILED. The numbers of "
              "this report are not converged.",
        "uk": "Перевірка точності: випадок перераховано з точнішими налаштуваннями ({ref}); "
              "пікові сили змінилися на {dev}, більше за допуск {tol}: НЕ ПРОЙДЕНО. Числові "
              "результати цього звіту не досягли збіжності."},
    "m_check_none": {
        "en": "No accuracy check was run for this result (solver.accuracy_check in the case "
              "file reruns it with 100 times tighter tolerances and compares the peak forces); "
              "the result rests on the error control above.",
        "uk": "Перевірку точності для цього результату не виконано (параметр "
              "solver.accuracy_check у файлі розрахункового випадку вмикає повторний розрахунок "
              "зі 100-кратно точнішими допусками та порівняння пікових сил); результат "
              "ґрунтується на наведеному контролі похибки."},
    "m_consistency": {
        "en": "Consistency of the stored data: the maxima of the formulas (19)–(22) in "
              "histories.csv, as the simulation wrote them (nothing is recomputed for this "
              "report), agree with summary.json to a relative {dev}.",
        "uk": "Узгодженість збережених даних: максимуми за формулами (19)–(22) у "
              "histories.csv, як їх записав розрахунок (для цього звіту нічого не "
              "перераховано), збігаються з summary.json з відносною точністю {dev}."},
    "m_not_t": {"en": "What the model does not cover", "uk": "Чого модель не охоплює"},
    "m_not": {
        "en": "Curves and cant; traction and braking; bump stops with free play; spin creep "
              "(neither creep law, the paper's or Kalker's, has a spin term, and the saturation "
              "acts on the longitudinal and lateral creep forces only); a friction coefficient "
              "that falls with the slip speed; flange friction and two-point contact creep on "
              "the flange; wheel climb past the flange height and wheel lift: the "
              "small-displacement model is not valid there, the results say where it stops "
              "being valid.",
        "uk": "Криві та піднесення зовнішньої рейки; тяга та гальмування; упори з вільним ходом; "
              "спін-крип (жоден із законів крипу — ні закон статті, ні закон Калкера — не має "
              "складової спіну, а насичення діє лише на поздовжню та поперечну сили крипу); "
              "зменшення коефіцієнта тертя зі зростанням швидкості ковзання; тертя на гребені та "
              "крип при двоточковому контакті; вкочування колеса на рейку понад висоту гребеня та "
              "відрив колеса: там модель малих переміщень не застосовна, результати вказують, де "
              "вона перестає бути застосовною."},
    "m_signs": {
        "en": "Axes: x forward, y to the left, z up. Wheel 1 = left, wheel 2 = right; ws1 leads. "
              "Forces are forces of the rail on the wheel. Y/Q is positive when the rail pushes "
              "the wheel towards the track centre (the flange-climbing sense).",
        "uk": "Осі: x уперед, y ліворуч, z угору. Колесо 1 — ліве, колесо 2 — праве; ws1 — "
              "перша за ходом. Сили — це сили дії рейки на колесо. Y/Q додатне, коли рейка "
              "штовхає колесо до осі колії (у напрямку вкочування гребеня)."},
    # -- results ----------------------------------------------------------------------------
    "r_maxima": {"en": "4.1 Maxima per wheelset (after the run-in)",
                 "uk": "4.1 Максимуми для кожної колісної пари (після перехідної ділянки)"},
    "r_maxima_note": {
        "en": "Largest absolute values over the evaluated samples ({n} samples, t = {t0} to "
              "{t1}), from summary.json. Directing force: as simulated (flange normal force).",
        "uk": "Найбільші абсолютні значення на оцінюваному відрізку (кількість відліків — {n}, "
              "t = {t0} … {t1}), за summary.json. Направляюча сила — модельована (нормальна сила "
              "в контакті гребеня)."},
    "col_wheelset": {"en": "wheelset", "uk": "колісна пара"},
    "col_frame_force": {"en": "frame force Y_fr", "uk": "рамна сила Y_fr"},
    "col_frame_force_total": {"en": "frame force incl. dampers",
                              "uk": "рамна сила з урахуванням демпферів"},
    "col_creep_lat": {"en": "lateral creep force", "uk": "поперечна сила крипу"},
    "col_creep_long": {"en": "longitudinal creep force", "uk": "поздовжня сила крипу"},
    "col_directing": {"en": "directing force (simulated)",
                      "uk": "направляюча сила (модель)"},
    "col_yq": {"en": "Y/Q", "uk": "Y/Q"},
    "col_wheel": {"en": "wheel", "uk": "колесо"},
    "col_qmin": {"en": "Q min", "uk": "Q мін"},
    "col_qmax": {"en": "Q max", "uk": "Q макс"},
    "col_qstatic": {"en": "Q static", "uk": "Q статичне"},
    "col_flange_frac": {"en": "flange contact", "uk": "контакт гребеня"},
    "col_creep_mu": {"en": "creep / μQ", "uk": "крип / μQ"},
    "col_yq_flange": {"en": "Y/Q climbing sense", "uk": "Y/Q у бік вкочування"},
    "r_wheels": {"en": "4.2 Per wheel", "uk": "4.2 Для кожного колеса"},
    "r_histories": {"en": "4.3 Time histories", "uk": "4.3 Часові залежності"},
    "fig_irr": {"en": "Rail positions applied under each wheelset",
                "uk": "Прикладені положення рейок під кожною колісною парою"},
    "fig_frame": {"en": "Frame force Y_fr, Eq. (3), per wheelset",
                  "uk": "Рамна сила Y_fr, формула (3), для кожної колісної пари"},
    "fig_creep": {"en": "Creep forces per wheel: lateral (7) and longitudinal (6)",
                  "uk": "Сили крипу на кожному колесі: поперечна (7) та поздовжня (6)"},
    "fig_directing": {
        "en": "Directing force of the flanging wheel: as simulated and by formulas (19), (21), "
              "(22) (the paper's Fig. 7); zero while the flange gap is open",
        "uk": "Направляюча сила набігаючого колеса: модельована та за формулами (19), (21), (22) "
              "(рис. 7 статті); дорівнює нулю, доки зазор між гребенем і рейкою не вибрано"},
    "fig_yq": {"en": "Y/Q of every wheel (climbing sense): raw and its 2 m mean, with the limit",
               "uk": "Y/Q кожного колеса (у бік вкочування): миттєве та середнє на 2 м, з "
                     "границею"},
    "fig_yq_formulas": {
        "en": "Y/Q of the flanging wheel, wheelset {ws}: 2 m means of Y/Q as simulated and of "
              "N_d/Q with N_d by (19), (21), (22), against the limit (the comparison of Fig. 7 "
              "in terms of criterion (23))",
        "uk": "Y/Q набігаючого колеса, колісна пара {ws}: середні на 2 м значення модельованого "
              "Y/Q та N_d/Q з N_d за (19), (21), (22) порівняно з границею (порівняння рис. 7 "
              "у термінах критерію (23))"},
    "cap_params": {"en": "Parameters of the resolved vehicle, with status and source",
                   "uk": "Параметри екіпажу зі статусом і джерелом"},
    "cap_maxima": {"en": "Largest absolute values per wheelset",
                   "uk": "Найбільші абсолютні значення для кожної колісної пари"},
    "cap_wheels": {"en": "Largest values per wheel", "uk": "Найбільші значення для кожного колеса"},
    "cap_formulas": {
        "en": "Directing force by formula against the simulated one, per wheelset, and the "
              "criterion (23) with each formula",
        "uk": "Направляюча сила за формулами порівняно з модельованою для кожної колісної пари "
              "та критерій (23) з кожною формулою"},
    "pos_leading": {"en": "leading", "uk": "передня"},
    "pos_trailing": {"en": "trailing", "uk": "задня"},
    "figure": {"en": "Figure", "uk": "Рисунок"},
    "table": {"en": "Table", "uk": "Таблиця"},
    # axis labels (plots)
    "ax_t": {"en": "time t [s]", "uk": "час t [с]"},
    "ax_x": {"en": "position of ws1 x [m]", "uk": "положення ws1 x [м]"},
    "ax_s": {"en": "track position of the wheelset [m]", "uk": "положення колісної пари на колії "
                                                              "[м]"},
    "ax_rail_lat": {"en": "lateral η [mm]", "uk": "гориз. η [мм]"},
    "ax_rail_ver": {"en": "vertical η [mm]", "uk": "верт. η [мм]"},
    "ax_force": {"en": "force [kN]", "uk": "сила [кН]"},
    "ax_frame": {"en": "Y_fr [kN]", "uk": "Y_fr [кН]"},
    "ax_directing": {"en": "N_d [kN]", "uk": "N_d [кН]"},
    "ax_yq": {"en": "Y/Q [-]", "uk": "Y/Q [-]"},
    "lg_left_rail": {"en": "left rail", "uk": "ліва рейка"},
    "lg_right_rail": {"en": "right rail", "uk": "права рейка"},
    "zoom": {"en": "detail", "uk": "фрагмент"},
    "lg_event": {"en": "first event: model not valid beyond",
                 "uk": "перша подія: далі модель не застосовна"},
    "lg_run_in": {"en": "run-in (not evaluated)", "uk": "перехідна ділянка (не оцінюється)"},
    "lg_lat_l": {"en": "lateral, left", "uk": "поперечна, ліве"},
    "lg_lat_r": {"en": "lateral, right", "uk": "поперечна, праве"},
    "lg_long_l": {"en": "longitudinal, left", "uk": "поздовжня, ліве"},
    "lg_long_r": {"en": "longitudinal, right", "uk": "поздовжня, праве"},
    "lg_simulated": {"en": "simulated", "uk": "модель"},
    "lg_eq": {"en": "formula ({n})", "uk": "формула ({n})"},
    "lg_limit": {"en": "limit {value}", "uk": "границя {value}"},
    "lg_raw_l": {"en": "left, raw", "uk": "ліве, миттєве"},
    "lg_raw_r": {"en": "right, raw", "uk": "праве, миттєве"},
    "lg_mean_l": {"en": "left, 2 m mean", "uk": "ліве, середнє 2 м"},
    "lg_mean_r": {"en": "right, 2 m mean", "uk": "праве, середнє 2 м"},
    # -- formulas ---------------------------------------------------------------------------
    "f_intro": {
        "en": "The directing force N_d by the paper's formulas, from the simulated frame and "
              "creep forces at every instant the flange gap of the wheelset is closed, against "
              "the directing force the model produced. (19) is the paper's improved formula, "
              "(20) and (21) those of forensic practice, (22) neglects the inclination of N_d.",
        "uk": "Направляюча сила N_d за формулами статті, обчислена з модельованих рамної сили та "
              "сил крипу в кожен момент, коли зазор між гребенем і рейкою в цієї колісної пари "
              "вибрано, порівняно з направляючою силою, яку дала модель. (19) — удосконалена "
              "формула статті, (20) і (21) — формули практики судових експертиз, (22) не враховує "
              "нахилу N_d."},
    "col_formula": {"en": "formula", "uk": "формула"},
    "col_expression": {"en": "expression", "uk": "вираз"},
    "col_neglects": {"en": "neglects", "uk": "не враховує"},
    "col_max": {"en": "maximum", "uk": "максимум"},
    "col_at_peak": {"en": "at the simulated peak", "uk": "у момент модельованого піку"},
    "col_err_peak": {"en": "error at the peak", "uk": "похибка в момент піку"},
    "col_contact": {"en": "contact samples", "uk": "відліків контакту"},
    "col_yq_eq": {"en": "(N_d/Q)2m and verdict", "uk": "(N_d/Q)2м та висновок"},
    "f_simulated": {"en": "simulated", "uk": "модель"},
    "f_conclusion_t": {"en": "Conclusion", "uk": "Висновок"},
    "f_conclusion": {
        "en": "Wheelset {ws} (largest simulated directing force, {sim}): formula ({low}) gives "
              "the lowest maximum, {low_val}, which is {diff} ({pct}) below formula (19) "
              "({eq19}) and {diff_sim} ({pct_sim}) below the simulated value. The highest is "
              "formula ({high}), {high_val}.",
        "uk": "Колісна пара {ws} (найбільша модельована направляюча сила, {sim}): формула ({low}) "
              "дає найменший максимум, {low_val}, що на {diff} ({pct}) менше, ніж за формулою "
              "(19) ({eq19}), і на {diff_sim} ({pct_sim}) менше за модельоване значення. "
              "Найбільший максимум дає формула ({high}): {high_val}."},
    "f_conclusion_yq": {
        "en": "In criterion (23) the formulas give (N_d/Q)2m = {values} against the limit "
              "{limit}.",
        "uk": "У критерії (23) формули дають (N_d/Q)2м = {values} при границі {limit}."},
    "f_disagree": {
        "en": "The formulas DISAGREE on the verdict: the criterion is satisfied with {passing} "
              "and violated with {failing}.",
        "uk": "Формули дають РІЗНІ висновки: критерій виконано за {passing} і не виконано за "
              "{failing}."},
    "f_disagree_creep": {
        "en": "Every formula that passes neglects the lateral creep forces: here, neglecting "
              "them understates N_d/Q and so the risk of derailment, as the paper finds for "
              "(21).",
        "uk": "Усі формули, за якими критерій виконано, не враховують поперечних сил крипу: тут "
              "їх неврахування занижує N_d/Q, а отже, і небезпеку сходження колеса з рейки, як це "
              "встановлено у статті для (21)."},
    "f_agree_pass": {"en": "All formulas give the same verdict: satisfied.",
                     "uk": "Усі формули дають однаковий висновок: виконано."},
    "f_agree_fail": {"en": "All formulas give the same verdict: violated.",
                     "uk": "Усі формули дають однаковий висновок: не виконано."},
    "f_no_contact": {"en": "No flange contact occurred: the directing force is zero by every "
                           "formula, and there is nothing to compare.",
                     "uk": "Контакту гребеня не було: направляюча сила за всіма формулами "
                           "дорівнює нулю, порівнювати немає чого."},
    "f_terms": {"en": "What each formula neglects", "uk": "Чого не враховує кожна формула"},
    "f_signs": {
        "en": "Orientation (railforce's reading; the paper does not state the signs): Y_fr "
              "positive towards the flanging rail, Y_f1, Y_f2 as the wheels apply them to the "
              "rails, positive towards the flanging rail. (22) estimates N_d sin γ_1 rather "
              "than N_d. ξ and b3 of (20): as page 1 lists them (ξ is not defined in the paper).",
        "uk": "Знаки (так їх прочитано в railforce; у статті знаки не наведено): Y_fr додатна в "
              "бік рейки, на яку набігає гребінь; Y_f1, Y_f2 — сили дії коліс на рейки, додатні в "
              "той самий бік. (22) оцінює N_d sin γ_1, а не N_d. ξ і b3 у (20) — як на с. 1 (ξ у "
              "статті не визначено)."},
    # -- appendix ---------------------------------------------------------------------------
    "repro_intro": {
        "en": "The simulation is reproduced from the case file (whose resolved form is appendix "
              "A; 'railforce validate CASE' prints the first 12 characters of its sha256), the "
              "report from the result folder.",
        "uk": "Розрахунок відтворюється з файлу розрахункового випадку (його повна форма — "
              "додаток А; команда «railforce validate CASE» виводить перші 12 символів його "
              "sha256), звіт — з теки результатів."},
    "repro_command": {"en": "The command that produced this report:",
                      "uk": "Команда, якою створено цей звіт:"},
    "repro_simulate": {"en": "To run the simulation again:",
                       "uk": "Щоб виконати розрахунок повторно:"},
    "no_messages": {"en": "The simulation wrote no warning.",
                    "uk": "Розрахунок не видав жодного попередження."},
    "versions_note": {"en": "Software that produced this report (the simulation was run by "
                            "railforce {sim}).",
                      "uk": "Програмне забезпечення, яким створено цей звіт (розрахунок виконано "
                            "railforce {sim})."},
    "json_note": {"en": "Values in SI units (m, s, kg, N, rad); 'written' is the value as written "
                        "in the vehicle file.",
                  "uk": "Значення в одиницях SI (м, с, кг, Н, рад); «written» — значення, як його "
                        "записано у файлі екіпажу."},
    # -- batch and search reports (railforce/report/batch.py) --------------------------------
    "doc_title_batch": {"en": "Dynamics of a rail vehicle: a sweep of cases",
                        "uk": "Динаміка рейкового екіпажу: серія розрахункових випадків"},
    "doc_title_search": {"en": "Dynamics of a rail vehicle: the critical value of a parameter",
                         "uk": "Динаміка рейкового екіпажу: критичне значення параметра"},
    "b_version": {"en": "railforce version (batch / report)",
                  "uk": "Версія railforce (серія / звіт)"},
    "b_sha256": {"en": "sha256 of batch.json", "uk": "sha256 файлу batch.json"},
    "b_definition_sha256": {"en": "sha256 of the sweep definition",
                            "uk": "sha256 опису серії"},
    "b_cases": {"en": "Cases", "uk": "Випадки"},
    "b_counts": {"en": "{total}: {done} computed, {failed} failed, {pending} not computed",
                 "uk": "{total}: розраховано {done}, з помилкою {failed}, не розраховано "
                       "{pending}"},
    "b_sha256_note": {
        "en": "The sha256 identifies batch.json byte for byte as it was read for this report "
              "(every run of the batch rewrites it); the sha256 of the sweep definition "
              "(appendix A) identifies what was asked for, that of each case (appendix C) the "
              "case.",
        "uk": "sha256 побайтово ідентифікує файл batch.json у тому вигляді, в якому його "
              "прочитано для цього звіту (кожен запуск серії його переписує); sha256 опису "
              "серії (додаток А) ідентифікує завдання, sha256 кожного випадку (додаток В) — "
              "сам випадок."},
    "b_description": {"en": "Description of the sweep", "uk": "Опис серії"},
    "b_sec_answer": {"en": "1. The answer: verdict of the safety criteria in every case",
                     "uk": "1. Відповідь: висновок за критеріями безпеки для кожного випадку"},
    "b_sec_sweep": {"en": "2. The sweep", "uk": "2. Серія розрахунків"},
    "b_sec_plots": {"en": "3. Maxima against the swept parameter",
                    "uk": "3. Максимуми залежно від змінюваного параметра"},
    "b_sec_results": {"en": "4. Maxima per case and wheelset",
                      "uk": "4. Максимуми для кожного випадку та колісної пари"},
    "b_sec_reference": {"en": "5. Published values against the computed ones",
                        "uk": "5. Опубліковані значення порівняно з розрахованими"},
    "b_sec_failed": {"en": "6. Cases that failed", "uk": "6. Випадки, розрахунок яких не вдався"},
    "b_app_definition": {"en": "A. The sweep definition as written (batch.json, "
                               "sweep.definition)",
                         "uk": "А. Опис серії, як його записано (batch.json, "
                               "sweep.definition)"},
    "b_app_criteria": {"en": "B. Every criterion of every case (governing wheel or axle)",
                       "uk": "Б. Кожен критерій для кожного випадку (визначальне колесо або "
                             "вісь)"},
    "b_app_cases": {"en": "C. The cases and their sha256", "uk": "В. Випадки та їх sha256"},
    "b_app_runs": {"en": "D. Runs of the batch, its notes and figure files",
                   "uk": "Г. Запуски серії, її примітки та файли рисунків"},
    "b_app_reproduce": {"en": "E. How to reproduce this report",
                        "uk": "Д. Як відтворити цей звіт"},
    "b_app_versions": {"en": "F. Versions", "uk": "Е. Версії програмного забезпечення"},
    # the answer
    "b_overall_fail": {
        "en": "At least one criterion is VIOLATED in {k} of the {n} computed cases: {cases}.",
        "uk": "У {k} з {n} розрахованих випадків щонайменше один критерій НЕ ВИКОНАНО: "
              "{cases}."},
    "b_overall_pass": {
        "en": "Every criterion evaluated is satisfied in {p} of the {n} computed cases.",
        "uk": "У {p} з {n} розрахованих випадків усі оцінені критерії виконано."},
    "b_overall_none": {
        "en": "In {z} of the computed cases no criterion was evaluated (speed 0: the EN 14363 "
              "processing over track distance does not apply).",
        "uk": "У {z} з розрахованих випадків жоден критерій не оцінювався (нульова швидкість: "
              "обробка за EN 14363 за відстанню вздовж колії не застосовна)."},
    "b_overall_failed": {
        "en": "{f} case(s) failed to compute and are not part of this answer (section 6).",
        "uk": "Розрахунок {f} випадку(-ів) не вдався; їх не враховано в цій відповіді "
              "(розділ 6)."},
    "b_overall_pending": {
        "en": "{m} case(s) were not computed (the batch is incomplete): the answer covers the "
              "computed cases only.",
        "uk": "{m} випадку(-ів) не розраховано (серію не завершено): відповідь стосується лише "
              "розрахованих випадків."},
    "b_overall_unconfirmed": {
        "en": "Verdicts of criteria whose limit or rule rests on an UNCONFIRMED source are "
              "indications, not findings: {names}.",
        "uk": "Висновки за критеріями, граничне значення або правило яких ґрунтується на НЕ "
              "ПІДТВЕРДЖЕНОМУ джерелі, є орієнтовними, а не остаточними: {names}."},
    "b_overall_creep": {
        "en": "In {k} of {n} evaluated cases ({cases}) some verdicts rest on creep forces above "
              "the friction limit under a linear creep law without saturation (column "
              "creep_above_friction of results.csv); check them with a saturated law.",
        "uk": "У {k} з {n} оцінених випадків ({cases}) частина висновків ґрунтується на силах "
              "крипу понад граничну силу тертя за лінійного закону крипу без насичення "
              "(стовпець creep_above_friction у results.csv); їх слід перевірити із законом з "
              "насиченням."},
    "b_overall_nothing": {"en": "No case was computed: there is no verdict.",
                          "uk": "Жодного випадку не розраховано: висновку немає."},
    "b_per_kind": {"en": "Per criterion", "uk": "За кожним критерієм"},
    "b_kind_pass": {"en": "{criterion}: satisfied in all {n} case(s) in which it was evaluated.",
                    "uk": "{criterion}: виконано в усіх {n} випадках, у яких його оцінювали."},
    "b_kind_fail": {"en": "{criterion}: VIOLATED in {k} of {n} case(s) ({cases}); satisfied in "
                          "{p}.",
                    "uk": "{criterion}: НЕ ВИКОНАНО в {k} з {n} випадків ({cases}); виконано "
                          "в {p}."},
    "b_kind_none": {"en": "{criterion}: not evaluated in any case.",
                    "uk": "{criterion}: не оцінювався в жодному випадку."},
    "b_kind_not_evaluated": {
        "en": "Not evaluated in {z} case(s) (no flange contact for (19)–(22), or speed 0).",
        "uk": "Не оцінювався в {z} випадку(-ах) (немає контакту гребеня для (19)–(22) або "
              "нульова швидкість)."},
    "b_kind_first": {
        "en": "Along {x}: first violated at {fail}; satisfied at {passing}, the value before.",
        "uk": "Зі зростанням {x}: уперше не виконано при {fail}; при попередньому значенні, "
              "{passing}, виконано."},
    "b_kind_first_low": {"en": "Along {x}: violated already at the lowest value, {fail}.",
                         "uk": "Зі зростанням {x}: не виконано вже при найменшому значенні "
                               "{fail}."},
    "b_kind_changes": {
        "en": "The verdict changes {c} times along {x}: the response is not monotonic in this "
              "range.",
        "uk": "Висновок змінюється {c} рази(-ів) зі зростанням {x}: залежність у цьому "
              "діапазоні не монотонна."},
    "b_kind_unconfirmed": {"en": "Its limit or rule rests on an UNCONFIRMED source.",
                           "uk": "Його граничне значення або правило ґрунтується на НЕ "
                                 "ПІДТВЕРДЖЕНОМУ джерелі."},
    "b_and_more": {"en": "and {n} more", "uk": "та ще {n}"},
    "b_cap_matrix": {
        "en": "The verdict of every criterion in every case: its governing wheel or axle (the "
              "smallest margin) passes or fails, with the margin; – : not evaluated.",
        "uk": "Висновок за кожним критерієм для кожного випадку: виконано чи не виконано для "
              "визначального колеса або осі (найменший запас), із запасом; – : не оцінювався."},
    "b_columns": {"en": "Columns", "uk": "Стовпці"},
    "b_col_case": {"en": "case", "uk": "випадок"},
    "b_col_all": {"en": "all criteria", "uk": "усі критерії"},
    "b_scenario": {"en": "scenario", "uk": "сценарій"},
    "b_case_file": {"en": "case file", "uk": "файл випадку"},
    "crit_any": {"en": "any criterion", "uk": "будь-який критерій"},
    "b_fig_margin": {
        "en": "Margin of each criterion (its governing wheel or axle) against {x}: below zero "
              "the criterion is violated",
        "uk": "Запас за кожним критерієм (визначальне колесо або вісь) залежно від {x}: нижче "
              "нуля критерій не виконано"},
    "ax_margin": {"en": "margin [%]", "uk": "запас [%]"},
    "lg_margin_limit": {"en": "limit (margin 0)", "uk": "границя (запас 0)"},
    # the sweep
    "b_base": {"en": "Base case", "uk": "Базовий випадок"},
    "b_base_title": {"en": "Title of the base case", "uk": "Назва базового випадку"},
    "b_base_inline": {"en": "written in the sweep definition (inline)",
                      "uk": "задано безпосередньо в описі серії"},
    "b_base_sha": {"en": "sha256 of the base case", "uk": "sha256 базового випадку"},
    "b_base_sha_none": {
        "en": "not recorded in batch.json (the base is not run itself); the sha256 of every "
              "case is in appendix C",
        "uk": "у batch.json не записано (базовий випадок окремо не розраховується); sha256 "
              "кожного випадку наведено в додатку В"},
    "b_source": {"en": "Sweep file", "uk": "Файл опису серії"},
    "b_case_files": {"en": "Case files", "uk": "Файли розрахункових випадків"},
    "b_x": {"en": "Parameter on the x axis", "uk": "Параметр на осі абсцис"},
    "b_none_x": {"en": "none (no parameter takes more than one value)",
                 "uk": "немає (жоден параметр не набуває більше одного значення)"},
    "b_n_cases": {"en": "Number of cases", "uk": "Кількість випадків"},
    "b_scenarios": {"en": "Scenarios", "uk": "Сценарії"},
    "b_histories": {"en": "Histories written per case", "uk": "Запис часових залежностей для "
                                                              "кожного випадку"},
    "yes": {"en": "yes", "uk": "так"},
    "no": {"en": "no", "uk": "ні"},
    "b_cap_params": {
        "en": "The swept parameters: what they set in the case, their quantity and SI unit, "
              "and their values",
        "uk": "Змінювані параметри: що вони задають у розрахунковому випадку, фізична "
              "величина, одиниця SI та значення"},
    "b_col_sets": {"en": "sets", "uk": "задає"},
    "b_col_quantity": {"en": "quantity", "uk": "величина"},
    "b_col_si": {"en": "SI unit", "uk": "одиниця SI"},
    "b_col_values": {"en": "values", "uk": "значення"},
    "q_none": {"en": "dimensionless", "uk": "безрозмірна"},
    "q_length": {"en": "length", "uk": "довжина"},
    "q_speed": {"en": "speed", "uk": "швидкість"},
    "q_time": {"en": "time", "uk": "час"},
    "q_frequency": {"en": "frequency", "uk": "частота"},
    "q_mass": {"en": "mass", "uk": "маса"},
    "q_inertia": {"en": "moment of inertia", "uk": "момент інерції"},
    "q_force": {"en": "force", "uk": "сила"},
    "q_stiffness": {"en": "stiffness", "uk": "жорсткість"},
    "q_damping": {"en": "damping", "uk": "демпфування"},
    "q_rotational_stiffness": {"en": "rotational stiffness", "uk": "кутова жорсткість"},
    "q_rotational_damping": {"en": "rotational damping", "uk": "кутове демпфування"},
    "q_angle": {"en": "angle", "uk": "кут"},
    # the plots
    "b_plots_intro": {
        "en": "Drawn for this report from results.csv: one point per computed case, the "
              "largest absolute value after the run-in. The batch's own figures (plots/, "
              "English labels) show the same numbers; appendix D lists them with their sha256.",
        "uk": "Побудовано для цього звіту за results.csv: одна точка на кожен розрахований "
              "випадок — найбільше абсолютне значення після перехідної ділянки. Власні рисунки "
              "серії (plots/, підписи англійською) показують ті самі числа; їх перелік із sha256 "
              "— у додатку Г."},
    "b_no_x": {
        "en": "No parameter takes more than one value along an axis (e.g. a set of case "
              "files): there is nothing to plot; the maxima are in section 4.",
        "uk": "Жоден параметр не набуває більше одного значення вздовж осі (наприклад, задано "
              "набір файлів розрахункових випадків): для графіків немає даних; максимуми наведено "
              "в розділі 4."},
    "b_fig_frame": {"en": "Maximum frame force Y_fr per wheelset against {x}{cf}",
                    "uk": "Максимальна рамна сила Y_fr для кожної колісної пари залежно від "
                          "{x}{cf}"},
    "b_fig_creep": {"en": "Maximum lateral creep force per wheelset against {x}{cf}",
                    "uk": "Максимальна поперечна сила крипу для кожної колісної пари залежно "
                          "від {x}{cf}"},
    "b_fig_directing": {"en": "Maximum directing force (simulated) per wheelset against "
                              "{x}{cf}",
                        "uk": "Максимальна направляюча сила (модель) для кожної колісної пари "
                              "залежно від {x}{cf}"},
    "b_fig_yq": {"en": "Maximum Y/Q per wheelset against {x}{cf}",
                 "uk": "Максимальне Y/Q для кожної колісної пари залежно від {x}{cf}"},
    "b_cf": {"en": " (cf. the paper's Fig. {n})", "uk": " (пор. рис. {n} статті)"},
    "ax_max_frame": {"en": "maximum Y_fr [kN]", "uk": "максимум Y_fr [кН]"},
    "ax_max_creep": {"en": "maximum lateral creep force [kN]",
                     "uk": "максимум поперечної сили крипу [кН]"},
    "ax_max_directing": {"en": "maximum N_d [kN]", "uk": "максимум N_d [кН]"},
    "ax_max_yq": {"en": "maximum Y/Q [-]", "uk": "максимум Y/Q [-]"},
    "lg_published": {"en": "published value", "uk": "опубліковане значення"},
    # the results
    "b_results_note": {
        "en": "Largest absolute values after the run-in, per case and wheelset, from "
              "results.csv (as the summary.json of each case gives them).",
        "uk": "Найбільші абсолютні значення після перехідної ділянки для кожного випадку та "
              "колісної пари за results.csv (так, як їх наводить summary.json кожного випадку)."},
    "b_cap_results": {"en": "Maxima per case and wheelset",
                      "uk": "Максимуми для кожного випадку та колісної пари"},
    # published values
    "b_ref_intro": {
        "en": "The published values given in the sweep definition (plots.reference), beside "
              "the maximum computed at the same value of {x}.",
        "uk": "Опубліковані значення, наведені в описі серії (plots.reference), поряд із "
              "максимумом, розрахованим при тому самому значенні {x}."},
    "b_ref_none": {"en": "The sweep definition gives no published value to compare with.",
                   "uk": "В описі серії не наведено опублікованих значень для порівняння."},
    "b_cap_ref": {"en": "Published values against the computed maxima",
                  "uk": "Опубліковані значення порівняно з розрахованими максимумами"},
    "b_col_at": {"en": "at", "uk": "при"},
    "b_col_published": {"en": "published", "uk": "опубліковане"},
    "b_col_computed": {"en": "computed", "uk": "розраховане"},
    "b_col_difference": {"en": "difference", "uk": "різниця"},
    "ref_frame_force": {"en": "frame force Y_fr", "uk": "рамна сила Y_fr"},
    "ref_creep_force": {"en": "lateral creep force", "uk": "поперечна сила крипу"},
    "ref_directing_force": {"en": "directing force", "uk": "направляюча сила"},
    "b_ref_missing": {"en": "no computed case at this value",
                      "uk": "немає розрахованого випадку при цьому значенні"},
    # failed cases
    "b_failed_none": {"en": "No case failed.", "uk": "Жоден розрахунок не завершився помилкою."},
    "b_failed_intro": {
        "en": "These cases were not computed to the end; their error as recorded (error.json, "
              "in English):",
        "uk": "Ці випадки не розраховано до кінця; помилку наведено так, як її записано "
              "(error.json, англійською):"},
    "b_col_error": {"en": "error", "uk": "помилка"},
    "b_pending": {"en": "Not computed (the batch is incomplete): {cases}.",
                  "uk": "Не розраховано (серію не завершено): {cases}."},
    "b_incomplete": {
        "en": "WARNING: the batch is incomplete: {m} of {n} cases were not computed. The "
              "answer covers the computed cases only; run the batch again to complete it.",
        "uk": "УВАГА: серію не завершено: {m} з {n} випадків не розраховано. Відповідь "
              "стосується лише розрахованих випадків; щоб завершити серію, запустіть її "
              "повторно."},
    "b_table_mismatch": {
        "en": "WARNING: results.csv does not list the cases of batch.json ({detail}): the files "
              "of this folder do not belong to the same run, or one was edited. This report "
              "cannot be relied on.",
        "uk": "УВАГА: results.csv не відповідає переліку випадків у batch.json ({detail}): "
              "файли цієї теки не належать до одного запуску або один із них було змінено. На "
              "цей звіт не можна покладатися."},
    # appendices
    "b_definition_note": {
        "en": "As written in the sweep file, in the JSON of batch.json: values with their units "
              "as written.",
        "uk": "Так, як записано у файлі опису серії, у формі JSON із batch.json: значення з "
              "одиницями, як їх записано."},
    "b_col_status": {"en": "status", "uk": "стан"},
    "b_status_done": {"en": "computed", "uk": "розраховано"},
    "b_status_failed": {"en": "FAILED", "uk": "ПОМИЛКА"},
    "b_status_pending": {"en": "not computed", "uk": "не розраховано"},
    "b_col_run": {"en": "run", "uk": "запуск"},
    "b_col_started": {"en": "started (UTC)", "uk": "початок (UTC)"},
    "b_col_finished": {"en": "finished (UTC)", "uk": "завершення (UTC)"},
    "b_col_executor": {"en": "executor", "uk": "спосіб виконання"},
    "b_col_n_computed": {"en": "computed", "uk": "розраховано"},
    "b_col_reused": {"en": "reused", "uk": "використано повторно"},
    "b_col_failed": {"en": "failed", "uk": "з помилкою"},
    "b_col_wall": {"en": "wall time", "uk": "тривалість обчислень"},
    "b_not_finished": {"en": "not finished (stopped)", "uk": "не завершено (перервано)"},
    "b_cap_runs": {"en": "Runs of the batch (batch.json, runs)",
                   "uk": "Запуски серії (batch.json, runs)"},
    "b_notes_t": {"en": "Notes of the batch, as written", "uk": "Примітки серії (мовою "
                                                               "оригіналу)"},
    "b_plot_files": {"en": "The batch's own figure files", "uk": "Власні файли рисунків серії"},
    "b_plot_missing": {"en": "missing", "uk": "відсутній"},
    "b_no_plot_files": {"en": "The batch wrote no figure files.",
                        "uk": "Серія не записала файлів рисунків."},
    "b_repro_intro": {
        "en": "The batch is run again (and resumed: cases already in the folder with the same "
              "sha256 are reused) from the sweep file, the report from the batch folder.",
        "uk": "Серія розраховується повторно (і продовжується: випадки, що вже є в теці з тим "
              "самим sha256, використовуються повторно) з файлу опису серії, звіт — з теки "
              "серії."},
    "b_repro_batch": {"en": "To run the batch again:", "uk": "Щоб виконати серію повторно:"},
    "b_versions_note": {"en": "Software that produced this report (the batch was run by "
                              "railforce {sim}).",
                        "uk": "Програмне забезпечення, яким створено цей звіт (серію розраховано "
                              "railforce {sim})."},
    # the search (railforce critical)
    "sr_title": {"en": "Critical value of {parameter} for {criterion}",
                 "uk": "Критичне значення параметра {parameter} за критерієм: {criterion}"},
    "sr_version": {"en": "railforce version (search / report)",
                   "uk": "Версія railforce (пошук / звіт)"},
    "sr_sha256": {"en": "sha256 of search.json", "uk": "sha256 файлу search.json"},
    "sr_sha256_note": {
        "en": "The sha256 identifies search.json byte for byte as it was read for this report; "
              "each evaluated case is identified by its sha256 (its folder: the first 16 "
              "digits, table 1).",
        "uk": "sha256 побайтово ідентифікує файл search.json у тому вигляді, в якому його "
              "прочитано для цього звіту; кожен оцінений випадок ідентифікується своїм sha256 "
              "(його тека — перші 16 символів, таблиця 1)."},
    "sr_sec_answer": {"en": "1. The answer: the critical value",
                      "uk": "1. Відповідь: критичне значення"},
    "sr_sec_evaluations": {"en": "2. Every evaluated value", "uk": "2. Усі оцінені значення"},
    "sr_sec_definition": {"en": "3. The search", "uk": "3. Параметри пошуку"},
    "sr_bracketed": {
        "en": "The first violation of the criterion lies between {parameter} = {passing} "
              "(satisfied) and {violating} (VIOLATED): the critical value is in ({passing}, "
              "{violating}], a bracket {width} wide (tolerance {tol}), after the scan and "
              "{iterations} narrowing iteration(s).",
        "uk": "Уперше критерій не виконано між {parameter} = {passing} (виконано) і "
              "{violating} (НЕ ВИКОНАНО): критичне значення лежить в інтервалі ({passing}; "
              "{violating}] шириною {width} (допуск {tol}), отриманому після початкового "
              "перебору та {iterations} ітерації(-й) звуження."},
    "sr_not_violated": {
        "en": "The criterion is satisfied at every evaluated value of {parameter} from {low} to "
              "{high}: there is no critical value in this range.",
        "uk": "Критерій виконано за всіх оцінених значень {parameter} від {low} до {high}: "
              "критичного значення в цьому діапазоні немає."},
    "sr_violated_at_low": {
        "en": "The criterion is VIOLATED already at the lowest value, {parameter} = {low}: the "
              "critical value lies below the range; search again from a lower value.",
        "uk": "Критерій НЕ ВИКОНАНО вже при найменшому значенні {parameter} = {low}: критичне "
              "значення лежить нижче діапазону; пошук слід повторити від меншого значення."},
    "sr_undetermined_failed": {
        "en": "UNDETERMINED: the evaluations around the crossing failed, or none succeeded "
              "(table 1).",
        "uk": "НЕ ВИЗНАЧЕНО: розрахунки поблизу зміни висновку не вдалися або не вдався жоден із "
              "розрахунків (таблиця 1)."},
    "sr_undetermined_iter": {
        "en": "UNDETERMINED: after {iterations} iterations the bracket ({passing}, {violating}] "
              "is still wider than the tolerance {tol}.",
        "uk": "НЕ ВИЗНАЧЕНО: після {iterations} ітерацій інтервал ({passing}; {violating}] "
              "усе ще ширший за допуск {tol}."},
    "sr_caveat": {
        "en": "The response of a vehicle need not be monotonic in a parameter (a resonance, "
              "flange contact that sets in and stops again). The search does not bisect "
              "blindly: it evaluated {scan} evenly spaced values (step {step}), took the first "
              "change from satisfied to violated and narrowed that bracket with {per} values "
              "per iteration. A violation narrower than the step can be missed, and the "
              "criterion may be satisfied again above the bracket.",
        "uk": "Реакція екіпажу не обов’язково монотонно залежить від параметра (резонанс, контакт "
              "гребеня, що виникає і знову зникає). Пошук не виконує сліпого поділу навпіл: "
              "оцінено рівномірно розташовані значення (кількість — {scan}, крок {step}), узято "
              "першу зміну від «виконано» до «не виконано» і цей інтервал звужено (значень на "
              "ітерацію — {per}). Порушення, вужче за крок, може бути пропущене, а вище інтервалу "
              "критерій знову може виконуватися."},
    "sr_crossings": {"en": "Changes of the verdict between scanned values:",
                     "uk": "Зміни висновку між значеннями початкового перебору:"},
    "sr_change_pv": {"en": "between {a} and {b}: satisfied → violated",
                     "uk": "між {a} і {b}: виконано → не виконано"},
    "sr_change_vp": {"en": "between {a} and {b}: violated → satisfied",
                     "uk": "між {a} і {b}: не виконано → виконано"},
    "sr_not_monotonic": {
        "en": "The verdict changes {n} times between scanned values: the response is NOT "
              "monotonic in this range; the first change is bracketed.",
        "uk": "Висновок змінюється {n} рази(-ів) між значеннями перебору: залежність у цьому "
              "діапазоні НЕ монотонна; визначено інтервал першої зміни."},
    "sr_failed_evals": {
        "en": "{n} evaluation(s) failed and are left out of the bracketing (table 1).",
        "uk": "Розрахунків, що не вдалися: {n}; їх не враховано під час визначення інтервалу "
              "(таблиця 1)."},
    "sr_col_governing": {"en": "governing wheel or axle", "uk": "визначальне колесо або вісь"},
    "sr_col_iteration": {"en": "iteration", "uk": "ітерація"},
    "sr_scan_iteration": {"en": "scan", "uk": "перебір"},
    "sr_eval_failed": {"en": "evaluation failed", "uk": "помилка розрахунку"},
    "sr_cap_evaluations": {
        "en": "Every evaluated value in increasing order: the verdict of the criterion, the "
              "margin of its governing wheel or axle (– : not evaluated, e.g. no flange "
              "contact), the iteration that evaluated it",
        "uk": "Усі оцінені значення за зростанням: висновок за критерієм, запас визначального "
              "колеса або осі (– : не оцінювався, наприклад немає контакту гребеня), ітерація, "
              "на якій значення оцінено"},
    "sr_fig_margin": {
        "en": "Margin of the governing wheel or axle against {parameter}; shaded: the bracket "
              "of the critical value",
        "uk": "Запас визначального колеса або осі залежно від {parameter}; затінено: "
              "інтервал критичного значення"},
    "lg_bracket": {"en": "bracket of the critical value", "uk": "інтервал критичного значення"},
    "lg_satisfied": {"en": "satisfied", "uk": "виконано"},
    "lg_violated": {"en": "violated", "uk": "не виконано"},
    "sr_parameter": {"en": "Parameter", "uk": "Параметр"},
    "sr_criterion": {"en": "Criterion", "uk": "Критерій"},
    "sr_range": {"en": "Range", "uk": "Діапазон"},
    "sr_tolerance": {"en": "Tolerance (width of the final bracket)",
                     "uk": "Допуск (ширина кінцевого інтервалу)"},
    "sr_scan": {"en": "Scan", "uk": "Початковий перебір"},
    "sr_scan_text": {"en": "{n} values, step {step}", "uk": "значень: {n}, крок {step}"},
    "sr_per": {"en": "Values per iteration", "uk": "Кількість значень на ітерацію"},
    "sr_iterations": {"en": "Iterations after the scan", "uk": "Кількість ітерацій після "
                                                               "перебору"},
    "sr_evaluations": {"en": "Evaluations", "uk": "Кількість оцінених значень"},
    "sr_fixed": {"en": "Further changes for every value (--set)",
                 "uk": "Інші зміни для кожного значення (--set)"},
    "sr_wall": {"en": "Wall time", "uk": "Тривалість обчислень"},
    "sr_app_json": {"en": "A. search.json as written", "uk": "А. search.json, як його записано"},
    "sr_app_notes": {"en": "B. Notes of the search, as written",
                     "uk": "Б. Примітки пошуку (мовою оригіналу)"},
    "sr_app_reproduce": {"en": "C. How to reproduce this report",
                         "uk": "В. Як відтворити цей звіт"},
    "sr_app_versions": {"en": "D. Versions", "uk": "Г. Версії програмного забезпечення"},
    "sr_repro_intro": {
        "en": "The search is run again (evaluations already in the folder are reused) from the "
              "base case, the report from the search folder.",
        "uk": "Пошук виконується повторно (результати розрахунків, що вже є в теці, "
              "використовуються повторно) з базового випадку, звіт — з теки пошуку."},
    "sr_repro_search": {"en": "To run the search again:", "uk": "Щоб виконати пошук повторно:"},
    "sr_versions_note": {"en": "Software that produced this report (the search was run by "
                               "railforce {sim}).",
                         "uk": "Програмне забезпечення, яким створено цей звіт (пошук виконано "
                               "railforce {sim})."},
    # -- irregularities of every type (simulate report, section 2.2) ------------------------
    "irr_table_all": {
        "en": "Irregularities as specified in the case; they add up rail by rail "
              "(docs/track.md). Signs: + to the left (lateral), + up (vertical). A sinusoid is "
              "η = w(s) H sin(2π (s − start) / L + phase), Eq. (4), (5), w the raised-cosine "
              "window.",
        "uk": "Нерівності, як їх задано в розрахунковому випадку; вони додаються для кожної "
              "рейки (docs/track.md). Знаки: + ліворуч (у плані), + угору (у профілі). "
              "Синусоїда: η = w(s) H sin(2π (s − початок) / L + фаза), формули (4), (5), w — "
              "вікно у формі піднятого косинуса."},
    "col_irr_n": {"en": "no.", "uk": "№"},
    "col_irr_what": {"en": "what and where", "uk": "що і де"},
    "type_defect": {"en": "isolated defect", "uk": "поодинока нерівність"},
    "type_psd": {"en": "random track (PSD)", "uk": "випадкові нерівності (СГП)"},
    "type_measured": {"en": "measured geometry", "uk": "виміряна геометрія колії"},
    "plane_both": {"en": "lateral and vertical", "uk": "у плані та в профілі"},
    "irr_sinusoid": {
        "en": "H = {amplitude}, L = {wavelength}, phase {phase}; from s = {start}, faded in "
              "over {fade_in}; {end}.",
        "uk": "H = {amplitude}, L = {wavelength}, фаза {phase}; від s = {start}, плавне "
              "наростання на довжині {fade_in}; {end}."},
    "irr_sinusoid_open": {"en": "no end (to the end of the run)",
                          "uk": "без кінця (до кінця розрахунку)"},
    "irr_sinusoid_end": {
        "en": "full amplitude to s = {full_to} (length {length}), faded out to s = {end}",
        "uk": "повна амплітуда до s = {full_to} (протяжність {length}), плавне згасання до "
              "s = {end}"},
    "irr_defect": {
        "en": "{shape}; amplitude {amplitude}, length {length}, centre at s = {position} "
              "(from s = {begin} to {end}).",
        "uk": "{shape}; амплітуда {amplitude}, протяжність {length}, центр при s = {position} "
              "(від s = {begin} до {end})."},
    "shape_kink": {"en": "kink (angular misalignment, corners rounded over {rounding})",
                   "uk": "кут (кутова нерівність, кути заокруглено на довжині {rounding})"},
    "shape_cusp": {"en": "cusp (pointed, concave flanks, apex rounded over {rounding})",
                   "uk": "загострена нерівність (увігнуті схили, вершину заокруглено на "
                         "довжині {rounding})"},
    "shape_cosine": {"en": "raised-cosine {sense}, ramps of {base}{plateau}",
                     "uk": "{sense} у формі піднятого косинуса, перехідні ділянки {base}"
                           "{plateau}"},
    "sense_dip": {"en": "dip", "uk": "просідання"},
    "sense_bump": {"en": "bump", "uk": "підйом"},
    "sense_left": {"en": "shift to the left", "uk": "зсув ліворуч"},
    "sense_right": {"en": "shift to the right", "uk": "зсув праворуч"},
    "shape_plateau": {"en": ", plateau {plateau}", "uk": ", ділянка сталого значення {plateau}"},
    "shape_twist": {
        "en": "twist: the cross-level z_L − z_R changes by {amplitude} over a base of {base} "
              "and back{plateau}",
        "uk": "перекіс: різниця рівнів рейок z_L − z_R змінюється на {amplitude} на базі {base} "
              "і повертається{plateau}"},
    "shape_gauge": {"en": "gauge {sense} by {size}, ramps of {base}{plateau}",
                    "uk": "{sense} колії на {size}, перехідні ділянки {base}{plateau}"},
    "sense_narrowing": {"en": "narrowing", "uk": "звуження"},
    "sense_widening": {"en": "widening", "uk": "розширення"},
    "rail_split": {"en": "both (half each, opposite ways)",
                   "uk": "обидві (кожна на половину, у протилежні боки)"},
    "irr_psd": {
        "en": "{spectrum}; components: {components}; wavelengths {shortest} to {longest}; "
              "seed {seed}; from s = {start} to {end} (length {length}), faded in and out over "
              "{fade_in}.",
        "uk": "{spectrum}; складові: {components}; довжини хвиль від {shortest} до {longest}; "
              "початкове число генератора (seed) {seed}; від s = {start} до {end} (протяжність "
              "{length}), плавне наростання та згасання на довжині {fade_in}."},
    "psd_fra": {"en": "US FRA spectrum, track class {grade} (classes 1 to 6, 6 the best)",
                "uk": "спектр FRA (США), клас колії {grade} (класи від 1 до 6, 6 — найкращий)"},
    "psd_erri_low": {"en": "ERRI B176 spectrum, low disturbance",
                     "uk": "спектр ERRI B176, низький рівень збурень"},
    "psd_erri_high": {"en": "ERRI B176 spectrum, high disturbance",
                      "uk": "спектр ERRI B176, високий рівень збурень"},
    "comp_alignment": {"en": "alignment", "uk": "положення в плані"},
    "comp_level": {"en": "level", "uk": "положення в профілі"},
    "comp_cross_level": {"en": "cross-level", "uk": "різниця рівнів рейок"},
    "comp_gauge": {"en": "gauge", "uk": "ширина колії"},
    "irr_measured": {
        "en": "file {file}, sha256 {sha256}; {rows} rows; from s = {start} to {end}; columns: "
              "{columns}{negated}; largest step allowed {max_gap}; faded in and out over "
              "{fade_in}; {band}.",
        "uk": "файл {file}, sha256 {sha256}; рядків: {rows}; від s = {start} до {end}; "
              "стовпці: {columns}{negated}; найбільший допустимий крок {max_gap}; плавне "
              "наростання та згасання на довжині {fade_in}; {band}."},
    "measured_negated": {"en": " (sign reversed: {names})",
                         "uk": " (знак змінено: {names})"},
    "band_none": {"en": "wavelength band: all, as recorded (no band-limiting filter)",
                  "uk": "смуга довжин хвиль: уся, як записано (без смугового фільтра)"},
    "band_limits": {"en": "wavelength band {shortest} to {longest}",
                    "uk": "смуга довжин хвиль від {shortest} до {longest}"},
    "band_en": {
        "en": "EN 13848-1 band {band}: alignment {lat}, level {ver} (zero-phase, order 4; "
              "gauge and cross-level limited at the short end only)",
        "uk": "смуга {band} за EN 13848-1: положення в плані {lat}, у профілі {ver} (без "
              "фазового зсуву, 4-го порядку; ширину колії та різницю рівнів рейок обмежено "
              "лише з боку коротких хвиль)"},
    "versine_text": {"en": "versines over a {chord} chord in {columns}, converted to geometry",
                     "uk": "стріли прогину на хорді {chord} у стовпцях {columns}, перетворені "
                           "на геометрію"},
    "interp_text": {"en": "between rows: {method}; glitch rows: {spikes}",
                    "uk": "між рядками: {method}; рядки-збої: {spikes}"},
    "interp_cubic": {"en": "cubic spline", "uk": "кубічний сплайн"},
    "interp_pchip": {"en": "monotone cubic (PCHIP)", "uk": "монотонний кубічний (PCHIP)"},
    "interp_linear": {"en": "linear", "uk": "лінійна"},
    "spikes_error": {"en": "refused", "uk": "відхиляються"},
    "spikes_remove": {"en": "replaced by the line through their neighbours",
                      "uk": "замінено прямою через сусідні рядки"},
    "spikes_keep": {"en": "kept as recorded", "uk": "залишено як записано"},
    "band_other": {"en": "wavelength band: {text}", "uk": "смуга довжин хвиль: {text}"},
    # -- the run verdict and what it rests on (every report's first page) -------------------
    "v_title": {"en": "Run verdict", "uk": "Висновок за розрахунком"},
    "v_satisfied": {
        "en": "SATISFIED: every criterion is satisfied on the evaluated stretch, and the model "
              "stayed within its range of validity.",
        "uk": "ВИКОНАНО: усі критерії виконано на оцінюваній ділянці, і модель не виходила за "
              "межі застосовності."},
    "v_violated": {"en": "VIOLATED: at least one criterion is violated.",
                   "uk": "НЕ ВИКОНАНО: щонайменше один критерій не виконано."},
    "v_undetermined": {
        "en": "UNDETERMINED: no criterion is violated on what was evaluated, but the criteria "
              "cannot be declared satisfied.",
        "uk": "НЕ ВИЗНАЧЕНО: на оціненому відрізку жоден критерій не порушено, але визнати "
              "критерії виконаними не можна."},
    "v_reason_violated": {"en": "{k} criterion result(s) violated: {names}.",
                          "uk": "Не виконано результатів за критеріями: {k} ({names})."},
    "v_reason_undetermined": {
        "en": "{k} criterion result(s) undetermined: {names}.",
        "uk": "Не визначено результатів за критеріями: {k} ({names})."},
    "v_reason_derailed": {
        "en": "The wheel derailed in the simulation: {event}. A derailment is a violation: the "
              "derailed wheel's criteria count as violated. The simulation followed the wheel "
              "to its derailment and stopped there; nothing after it is computed.",
        "uk": "Колесо зійшло з рейки в моделюванні: {event}. Схід з рейки є порушенням: "
              "критерії колеса, що зійшло з рейки, вважаються невиконаними. Розрахунок "
              "простежив колесо до сходу з рейки й зупинився там; після цього нічого не "
              "обчислюється."},
    "v_first_event_derailed": {
        "en": "the wheel derailed (a violation, not a limit of the model): {event}",
        "uk": "колесо зійшло з рейки (порушення, а не межа застосовності моделі): {event}"},
    "v_reason_event": {
        "en": "The model left its range of validity: {event}; nothing after it is evaluated.",
        "uk": "Модель вийшла за межі застосовності: {event}; після цього нічого не "
              "оцінюється."},
    "v_reason_no_criteria": {"en": "No criterion was evaluated.",
                             "uk": "Жоден критерій не оцінювався."},
    "v_recorded": {"en": "As recorded in summary.json (verdict.reasons, in English): {text}",
                   "uk": "Як записано в summary.json (verdict.reasons, англійською): {text}"},
    "v_rests": {"en": "What the answer rests on", "uk": "На чому ґрунтується відповідь"},
    "v_validity": {"en": "Range of validity", "uk": "Межі застосовності"},
    "v_validity_ok": {"en": "no wheel lift, wheel climb or flange overrun",
                      "uk": "без відриву колеса, вкочування гребеня чи переходу гребеня через "
                            "головку рейки"},
    "v_validity_unknown": {"en": "not checked (older result folder)",
                           "uk": "не перевірялися (тека результатів попередньої версії)"},
    "v_first_event": {"en": "first event: {event}", "uk": "перша подія: {event}"},
    "v_stretch": {"en": "Evaluated stretch", "uk": "Оцінювана ділянка"},
    "v_stretch_text": {"en": "leading wheelset from x = {a} to {b}",
                       "uk": "перша колісна пара від x = {a} до {b}"},
    "v_stretch_track": {"en": "track under each wheelset: {items}",
                        "uk": "ділянка колії під кожною колісною парою: {items}"},
    "v_stretch_none": {"en": "none (no criterion evaluated)",
                       "uk": "немає (критерії не оцінювалися)"},
    "v_creep": {"en": "Creep forces above μQ", "uk": "Сили крипу понад μQ"},
    "v_creep_yes": {
        "en": "YES: {k} verdict(s) rest on creep forces above the friction limit (linear law "
              "without saturation): indications until checked with a saturated law",
        "uk": "ТАК: висновків, що ґрунтуються на силах крипу понад граничну силу тертя "
              "(лінійний закон без насичення): {k}; до перевірки із законом з насиченням вони "
              "є орієнтовними"},
    "v_creep_flag": {
        "en": "YES: some verdicts rest on creep forces above the friction limit (linear law "
              "without saturation)",
        "uk": "ТАК: частина висновків ґрунтується на силах крипу понад граничну силу тертя "
              "(лінійний закон без насичення)"},
    "v_creep_no": {"en": "no verdict rests on creep forces above μQ",
                   "uk": "жоден висновок не ґрунтується на силах крипу понад μQ"},
    "v_creep_unknown": {"en": "not recorded", "uk": "не записано"},
    "v_law": {"en": "Creep law and saturation", "uk": "Закон крипу та насичення"},
    "v_law_text": {"en": "{law}; saturation: {saturation}", "uk": "{law}; насичення: {saturation}"},
    "sat_name_none": {"en": "none (creep forces may exceed μQ)",
                      "uk": "немає (сили крипу можуть перевищувати μQ)"},
    "sat_name_polach": {"en": "Polach", "uk": "за Полахом"},
    "sat_name_shen-hedrick-elkins": {"en": "Shen–Hedrick–Elkins (UNCONFIRMED)",
                                     "uk": "за Шеном–Хедріком–Елкінсом (НЕ ПІДТВЕРДЖЕНО)"},
    "v_contact": {"en": "Wheel-rail contact", "uk": "Контакт колеса з рейкою"},
    "v_contact_profiles": {
        "en": "from the profiles: {wheel} on {rail}{others}, rail inclination {incl}",
        "uk": "за профілями: {wheel} на {rail}{others}, підуклонка рейок {incl}"},
    "v_contact_default": {
        "en": "— railforce's default for the gauge (new standard profiles), not the "
              "measured wheels and rails of the case",
        "uk": "— типові профілі railforce для цієї колії (нові стандартні), а не виміряні "
              "колеса й рейки випадку"},
    "v_flange_fastsim": {
        "en": "the flange contact's creep forces by Kalker's FASTSIM with the flange's spin "
              "(contact.flange_creep: fastsim)",
        "uk": "сили крипу в контакті гребеня за FASTSIM Калкера зі спіном гребеня "
              "(contact.flange_creep: fastsim)"},
    "v_flange_polach": {
        "en": "the flange contact's creep forces by Kalker's linear theory and Polach's "
              "saturation, without spin (contact.flange_creep: polach)",
        "uk": "сили крипу в контакті гребеня за лінійною теорією Калкера з насиченням Поляха, "
              "без спіну (contact.flange_creep: polach)"},
    "v_contact_conicity": {
        "en": "the reference article's conicity model (tread and flange-side conicity of the "
              "vehicle file)",
        "uk": "модель конусності статті (конусність поверхні катання і прикореневої зони "
              "гребеня з файлу рухомого складу)"},
    "v_friction": {"en": "Friction coefficients", "uk": "Коефіцієнти тертя"},
    "v_friction_text": {
        "en": "μ = {tread} on the tread (creep saturation), μ = {flange} on the flange "
              "(Nadal's limit, the 1520 mm coefficient of stability)",
        "uk": "μ = {tread} по поверхні катання (насичення крипу), μ = {flange} по гребеню "
              "(границя Надаля, коефіцієнт стійкості для колії 1520 мм)"},
    "v_friction_text_profile": {
        "en": "μ = {tread} on the tread (creep saturation), μ = {flange} on the flange (the "
              "flange's creep forces, Nadal's limit, the 1520 mm coefficient of stability)",
        "uk": "μ = {tread} по поверхні катання (насичення крипу), μ = {flange} по гребеню "
              "(сили крипу гребеня, границя Надаля, коефіцієнт стійкості для колії 1520 мм)"},
    "v_eq20": {"en": "ξ and b3 of (20)", "uk": "ξ і b3 у (20)"},
    "v_eq20_text": {
        "en": "ξ = {xi} ({xi_why}), b3 = {b3} ({b3_why}); (20) is compared with the model's "
              "directing force, no criterion uses it",
        "uk": "ξ = {xi} ({xi_why}), b3 = {b3} ({b3_why}); (20) лише порівнюється з "
              "направляючою силою моделі, жоден критерій її не використовує"},
    "v_eq20_xi_default": {
        "en": "not defined in the paper; the default 1 puts the flange force at the flanging "
              "wheel's tread contact, as the model applies it",
        "uk": "у статті не визначено; типове значення 1 — сила на гребені в точці контакту "
              "поверхні катання набігаючого колеса, як її прикладає модель"},
    "v_eq20_b3_default": {"en": "the wheel radius: the frame force acts at axle height",
                          "uk": "радіус колеса: рамна сила діє на висоті осі"},
    "v_eq20_case": {"en": "set in the case file", "uk": "задано в розрахунковому випадку"},
    "v_params": {"en": "Vehicle parameters", "uk": "Параметри екіпажу"},
    "v_params_text": {
        "en": "{a} of {n} are assumed (status 'assumed'); the others come from the paper, a "
              "standard, measurement or the case file",
        "uk": "прийнято без джерела (статус «прийнято»): {a} з {n}; решта — зі статті, "
              "стандарту, вимірювань або розрахункового випадку"},
    "v_params_unknown": {"en": "not recorded", "uk": "не записано"},
    "undetermined": {"en": "UNDETERMINED", "uk": "НЕ ВИЗНАЧЕНО"},
    "overall_undetermined": {
        "en": "{k} of {n} criteria are UNDETERMINED (satisfied on the stretch evaluated, but "
              "not on the whole run): {names}.",
        "uk": "{k} з {n} критеріїв НЕ ВИЗНАЧЕНО (виконано на оціненому відрізку, але не на "
              "всьому розрахунку): {names}."},
    "s_event": {
        "en": "The criterion is VIOLATED: {event} at x = {x} decides it (on the stretch before "
              "the event the value was {before}).",
        "uk": "Критерій НЕ ВИКОНАНО: його визначає подія «{event}» при x = {x} (на ділянці до "
              "цієї події значення становило {before})."},
    "not_evaluated": {"en": "not evaluated", "uk": "не оцінювалося"},
    "s_undetermined": {
        "en": "On the stretch evaluated the value is within the limit (margin {margin}), but "
              "the verdict is UNDETERMINED{reason}.",
        "uk": "На оціненому відрізку значення в межах границі (запас {margin}), але висновок "
              "НЕ ВИЗНАЧЕНО{reason}."},
    "s_undetermined_reason": {"en": ": {reason} (as recorded)",
                              "uk": ": {reason} (як записано, англійською)"},
    "validity_derailed": {
        "en": "The simulation followed the wheel to its derailment (contact.model: climb, the "
              "contact of large wheel motion): the derailment below is a result and a "
              "violation, not the model leaving its range. The criteria are evaluated on the "
              "stretch before it, and the derailed wheel counts as violated.",
        "uk": "Розрахунок простежив колесо до його сходу з рейки (contact.model: climb, "
              "контакт великих переміщень колеса): наведений нижче схід з рейки є результатом "
              "і порушенням, а не виходом моделі за межі застосовності. Критерії оцінено на "
              "ділянці до нього, а колесо, що зійшло з рейки, вважається таким, що не виконує "
              "критерій."},
    "validity_events_cut": {
        "en": "The small-displacement model is NOT valid beyond the first event below: the "
              "criteria are evaluated on the stretch before it only, and a wheel that lifted "
              "or overran its rail counts as violated.",
        "uk": "Модель малих переміщень НЕ застосовна після першої з наведених нижче подій: "
              "критерії оцінено лише на ділянці до неї, а колесо, що відірвалося від рейки або "
              "перейшло через її головку, вважається таким, що не виконує критерій."},
    "json_note_cut": {
        "en": "The sample arrays of a measured file (one value per row) show their first values "
              "and the last; the file is identified by its sha256 and number of rows, every "
              "value is in case.resolved.json.",
        "uk": "Масиви відліків файлу вимірювань (одне значення на рядок) показано першими "
              "значеннями та останнім; файл ідентифікують його sha256 і кількість рядків, усі "
              "значення містить case.resolved.json."},
    # -- long texts cut for the page ---------------------------------------------------------
    "cut_note": {"en": "… [{n} more characters: the full text is in {where}]",
                 "uk": "… [ще {n} символів: повний текст — у {where}]"},
    "cut_list": {"en": "… and {n} more (the full list is in {where})",
                 "uk": "… та ще {n} (повний перелік — у {where})"},
    # -- the answer of a batch and of a search: validity of every case ----------------------
    "b_answer_counts": {
        "en": "{n} case(s): {s} satisfied, {v} VIOLATED, {u} UNDETERMINED{failed}{pending}.",
        "uk": "Випадків: {n}; виконано — {s}, НЕ ВИКОНАНО — {v}, НЕ ВИЗНАЧЕНО — {u}"
              "{failed}{pending}."},
    "b_answer_failed": {"en": " ({f} of them failed to compute)",
                        "uk": " (з них розрахунок не вдався: {f})"},
    "b_answer_pending": {"en": "; {m} not computed", "uk": "; не розраховано — {m}"},
    "b_answer_governing": {
        "en": "The governing case is {case}: {criterion}, {where}, margin {margin} ({state}).",
        "uk": "Визначальний випадок — {case}: {criterion}, {where}, запас {margin} ({state})."},
    "b_answer_undetermined": {
        "en": "Undetermined first of all: {case} ({reason}).",
        "uk": "Не визначено насамперед: {case} ({reason})."},
    "b_answer_rests": {
        "en": "The governing case rests on {law}, saturation: {saturation}; {params}; {creep}.",
        "uk": "Визначальний випадок ґрунтується на такому: {law}, насичення: {saturation}; "
              "{params}; {creep}."},
    "b_answer_params": {"en": "{a} of {n} vehicle parameters assumed",
                        "uk": "прийнятих параметрів екіпажу: {a} з {n}"},
    "b_answer_params_unknown": {"en": "the status of the vehicle parameters is not recorded",
                                "uk": "статус параметрів екіпажу не записано"},
    "b_answer_creep": {
        "en": "in {k} of {n} evaluated case(s) some verdicts rest on creep forces above μQ",
        "uk": "у {k} з {n} оцінених випадків частина висновків ґрунтується на силах крипу понад "
              "μQ"},
    "b_answer_creep_none": {"en": "no verdict of any case rests on creep forces above μQ",
                            "uk": "жоден висновок жодного випадку не ґрунтується на силах "
                                  "крипу понад μQ"},
    "b_answer_nothing": {"en": "No case was computed: there is no answer.",
                         "uk": "Жодного випадку не розраховано: відповіді немає."},
    "b_kind_undetermined": {"en": "UNDETERMINED in {u} case(s) ({cases}).",
                            "uk": "НЕ ВИЗНАЧЕНО у {u} випадку(-ах) ({cases})."},
    "b_not_satisfied": {"en": "Cases that are not satisfied, with their reason",
                        "uk": "Випадки, для яких критерії не виконано або висновок не "
                              "визначено, з причиною"},
    "b_col_verdict": {"en": "verdict", "uk": "висновок"},
    "b_col_reason": {"en": "reason", "uk": "причина"},
    "b_reason_violated": {"en": "violated: {names}", "uk": "не виконано: {names}"},
    "b_reason_failed": {"en": "the run failed: {error}", "uk": "розрахунок не вдався: {error}"},
    "b_reason_derailed": {"en": "the wheel derailed in the simulation (a violation): {event}",
                          "uk": "колесо зійшло з рейки в моделюванні (порушення): {event}"},
    "b_reason_event": {"en": "the model left its range: {event}",
                       "uk": "модель вийшла за межі застосовності: {event}"},
    "b_reason_none": {"en": "no criterion was evaluated", "uk": "жоден критерій не оцінювався"},
    "b_reason_unknown": {"en": "no reason recorded", "uk": "причину не записано"},
    "b_state_satisfied": {"en": "satisfied", "uk": "виконано"},
    "b_state_violated": {"en": "VIOLATED", "uk": "НЕ ВИКОНАНО"},
    "b_state_undetermined": {"en": "UNDETERMINED", "uk": "НЕ ВИЗНАЧЕНО"},
    "b_cell_undetermined": {"en": "UNDET.", "uk": "НЕ ВИЗН."},
    "b_col_validity": {"en": "evaluated, validity", "uk": "оцінено, застосовність"},
    "b_validity_note": {
        "en": "Evaluated, validity: the stretch of the leading wheelset that was evaluated (x "
              "from … to), the first validity event with its position, and “> μQ” where a "
              "verdict rests on creep forces above the friction limit.",
        "uk": "Оцінено, застосовність: оцінена ділянка першої колісної пари (x від … до), "
              "перша подія, що виводить модель за межі застосовності, з її положенням, і "
              "«> μQ», якщо висновок ґрунтується на силах крипу понад граничну силу тертя."},
    "ev_short_wheel_lift": {"en": "wheel lift at", "uk": "відрив колеса при"},
    "ev_short_wheel_climb": {"en": "wheel climb at", "uk": "вкочування при"},
    "ev_short_flange_overrun": {"en": "flange overrun at", "uk": "перехід гребеня при"},
    "ev_short_rail_deflection": {"en": "rail pushed aside at", "uk": "відтиснення рейки при"},
    "b_fig_margin_series": {
        "en": "Smallest margin of all criteria (the governing one) in each series against {x}"
              "{shown}: below zero a criterion is violated",
        "uk": "Найменший запас за всіма критеріями (визначальний) у кожній серії залежно від {x}"
              "{shown}: нижче нуля критерій не виконано"},
    "b_shown_margin": {
        "en": " ({k} of {n} series shown: those with the smallest margin; every case is in "
              "table 1)",
        "uk": " (показано {k} з {n} серій — з найменшим запасом; усі випадки наведено в "
              "таблиці 1)"},
    "b_over_ws": {
        "en": "; with several series, the largest value over the wheelsets of each series{shown}",
        "uk": "; за кількох серій — найбільше значення за всіма колісними парами кожної серії"
              "{shown}"},
    "b_shown_max": {
        "en": " ({k} of {n} series shown: those with the largest values; every case is in "
              "section 4)",
        "uk": " (показано {k} з {n} серій — з найбільшими значеннями; усі випадки наведено в "
              "розділі 4)"},
    "lg_undetermined": {"en": "undetermined or failed", "uk": "не визначено або помилка"},
    "b_series_base": {"en": "the other parameters as in the base case",
                      "uk": "інші параметри — як у базовому випадку"},
    # human names of swept parameters
    "p_speed": {"en": "speed", "uk": "швидкість руху"},
    "p_distance": {"en": "distance", "uk": "відстань"},
    "p_duration": {"en": "simulated time", "uk": "тривалість руху"},
    "p_every_irr": {"en": "{field} of every irregularity", "uk": "{field} всіх нерівностей"},
    "p_irr": {"en": "{field} of irregularity {n}", "uk": "{field} нерівності {n}"},
    "p_vehicle": {"en": "vehicle: {name}", "uk": "екіпаж: {name}"},
    "p_solver": {"en": "solver: {name}", "uk": "розв’язувач: {name}"},
    "p_criteria": {"en": "criteria: {name}", "uk": "критерії: {name}"},
    "f_amplitude": {"en": "amplitude", "uk": "амплітуда"},
    "f_wavelength": {"en": "wavelength", "uk": "довжина хвилі"},
    "f_phase": {"en": "phase", "uk": "фаза"},
    "f_start": {"en": "start", "uk": "початок"},
    "f_fade_in": {"en": "fade-in", "uk": "плавне наростання"},
    "f_length": {"en": "length", "uk": "протяжність"},
    "f_position": {"en": "position", "uk": "положення"},
    "f_base": {"en": "base", "uk": "база"},
    "f_rounding": {"en": "rounding", "uk": "заокруглення"},
    "f_seed": {"en": "seed", "uk": "seed генератора"},
    "f_fra_class": {"en": "FRA class", "uk": "клас FRA"},
    "vp_wheel.flange_angle": {"en": "flange angle γ_1", "uk": "кут нахилу гребеня γ_1"},
    "vp_wheel.tread_conicity": {"en": "tread conicity n_2", "uk": "конусність поверхні кочення "
                                                              "n_2"},
    "vp_wheel.flange_conicity": {"en": "flange-side conicity n_1",
                                 "uk": "конусність з боку гребеня n_1"},
    "vp_wheel.radius": {"en": "wheel radius r", "uk": "радіус колеса r"},
    # the search
    "sr_undetermined_evals": {
        "en": "UNDETERMINED: the criterion is not violated at any evaluated value of "
              "{parameter} from {low} to {high}, but {k} of {n} evaluations are undetermined "
              "or failed ({values}): a critical value may lie at or below {first}.",
        "uk": "НЕ ВИЗНАЧЕНО: за жодного оціненого значення {parameter} від {low} до {high} "
              "критерій не порушено, але {k} з {n} розрахунків не визначено або вони не вдалися "
              "({values}): критичне значення може лежати при {first} або нижче."},
    "sr_bracket_undetermined": {
        "en": "UNDETERMINED: the criterion is satisfied at {parameter} = {passing}; the next "
              "value evaluated, {upper}, is undetermined ({reason}). An undetermined value is "
              "not safe: the first crossing lies in ({passing}, {upper}], but it is not a "
              "proven violation.",
        "uk": "НЕ ВИЗНАЧЕНО: за {parameter} = {passing} критерій виконано; для наступного "
              "оціненого значення, {upper}, висновок не визначено ({reason}). Невизначене "
              "значення не вважається безпечним: перша зміна висновку лежить в інтервалі "
              "({passing}; {upper}], але це не доведене порушення."},
    "sr_undetermined_at_low": {
        "en": "UNDETERMINED already at the lowest value, {parameter} = {low} ({reason}): "
              "nothing in the range can be called safe; search again from a lower value.",
        "uk": "НЕ ВИЗНАЧЕНО вже при найменшому значенні {parameter} = {low} ({reason}): "
              "жодне значення діапазону не можна вважати безпечним; пошук слід повторити від "
              "меншого значення."},
    "sr_rests": {
        "en": "The evaluations rest on {law}, saturation: {saturation}; {params}; {creep}.",
        "uk": "Розрахунки ґрунтуються на такому: {law}, насичення: {saturation}; {params}; "
              "{creep}."},
    "sr_change": {"en": "between {a} and {b}: {before} → {after}",
                  "uk": "між {a} і {b}: {before} → {after}"},
    "sr_outside_range": {
        "en": "{role}, {value}, left the model's range: {event}; nothing after it is "
              "evaluated, and a validity event is a violation or undetermined, never a pass "
              "(table 1).",
        "uk": "{role}, {value}: модель вийшла за межі своєї застосовності — {event}; після "
              "цього нічого не оцінюється, а подія виходу за межі — це порушення або "
              "невизначеність, але ніколи не виконання (таблиця 1)."},
    "sr_role_upper": {"en": "The upper end of the bracket", "uk": "Верхня межа інтервалу"},
    "sr_role_passing": {"en": "The passing end of the bracket",
                        "uk": "Межа інтервалу, де критерій виконано"},
    "sr_role_evaluated": {"en": "An evaluation", "uk": "Розрахунок"},
    "sr_failed_evals_counted": {
        "en": "{n} evaluation(s) failed: each counts as undetermined, never as safe (table 1).",
        "uk": "Розрахунків, що не вдалися: {n}; кожен вважається невизначеним, а не безпечним "
              "(таблиця 1)."},
    "sr_not_satisfied": {
        "en": "Evaluations that are not satisfied without being violated: {items}.",
        "uk": "Розрахунки з висновком «не визначено» або з помилкою: {items}."},
    "sr_eval_undetermined": {"en": "undetermined", "uk": "не визначено"},
    # the search of several criteria: how conservative each was against the derailment
    # (railforce critical --criterion derailed --criterion ..., docs/batch.md section 6)
    "cmp_sec": {"en": "How conservative each criterion was",
                "uk": "Наскільки консервативним був кожен критерій"},
    "cmp_cap": {"en": "Each criterion's first exceedance against the derailment of the wheel in "
                      "the simulation, on the same runs.",
                "uk": "Перше перевищення кожного критерію порівняно зі сходом колеса з рейки в "
                      "моделюванні, на тих самих розрахунках."},
    "cmp_intro": {
        "en": "The reference is the derailment in the simulation (contact.model: climb; its "
              "derailed event: a flange tip over its rail's crown, or a wheel fallen off its "
              "rail). For each criterion the value at which it was first exceeded is compared "
              "with the value at which the wheel first derailed, both found by the same search "
              "on the same runs. A criterion exceeded only above the derailment, or never, is "
              "NOT conservative: it did not warn of the danger.",
        "uk": "Еталоном є схід колеса з рейки в моделюванні (contact.model: climb; подія "
              "derailed — вершина гребеня вище від поверхні кочення рейки або колесо, що впало "
              "з рейки). Для кожного критерію значення, за якого його вперше перевищено, "
              "порівнюється зі значенням, за якого колесо вперше зійшло з рейки; обидва "
              "знайдено тим самим пошуком на тих самих розрахунках. Критерій, перевищений лише "
              "вище від значення сходу або не перевищений взагалі, НЕ є консервативним: він "
              "не попередив про небезпеку."},
    "cmp_caveat": {
        "en": "Both are first crossings found at the scan's step ({step}) and narrowed to the "
              "tolerance ({tol}): a derailment in a window narrower than the step can be "
              "missed, so a criterion called conservative is so at that resolution only; above "
              "a first crossing a response may be satisfied again.",
        "uk": "В обох випадках це перші зміни висновку, знайдені з кроком початкового "
              "перебору ({step}) і звужені до допуску ({tol}): схід у вікні, вужчому за крок, "
              "може бути пропущено, тож критерій, названий консервативним, є таким лише з цією "
              "роздільністю; вище від першої зміни висновку реакція може знову задовольняти "
              "критерій."},
    "cmp_not_monotonic": {
        "en": "The derailment is NOT monotonic in this range ({n} changes between scanned "
              "values): the first derailment is compared.",
        "uk": "Схід з рейки НЕ є монотонним у цьому діапазоні (змін між значеннями перебору: "
              "{n}): порівнюється перший схід."},
    "cmp_no_derailed": {
        "en": "No comparison: the derailment (criterion derailed, contact.model: climb) was not "
              "searched; the answers stand side by side.",
        "uk": "Порівняння немає: схід з рейки (критерій derailed, contact.model: climb) не "
              "шукали; відповіді наведено поруч."},
    "cmp_derailed_label": {"en": "Derailment in the simulation (derailed)",
                           "uk": "Схід колеса з рейки в моделюванні (derailed)"},
    "cmp_derailed_source": {
        "en": "the simulation itself: contact.model climb (docs/climb.md, section 7)",
        "uk": "саме моделювання: contact.model climb (docs/climb.md, розділ 7)"},
    "cmp_col_first": {"en": "First exceeded", "uk": "Уперше перевищено"},
    "cmp_col_derailed": {"en": "Wheel derailed", "uk": "Схід колеса"},
    "cmp_col_margin": {"en": "Below the derailment by", "uk": "Нижче від сходу на"},
    "cmp_col_verdict": {"en": "Verdict", "uk": "Висновок"},
    "cmp_col_sources": {"en": "Sources", "uk": "Джерела"},
    "cmp_none_up_to": {"en": "not up to {high}", "uk": "не до {high}"},
    "cmp_at_least": {"en": "at least {m}", "uk": "щонайменше {m}"},
    "cmp_by_derailment_short": {"en": "(by the derailment)", "uk": "(через схід)"},
    "cmp_reference": {"en": "reference", "uk": "еталон"},
    "cmp_conservative": {"en": "conservative", "uk": "консервативний"},
    "cmp_no_margin": {"en": "NO MARGIN", "uk": "БЕЗ ЗАПАСУ"},
    "cmp_not_conservative": {"en": "NOT CONSERVATIVE", "uk": "НЕ КОНСЕРВАТИВНИЙ"},
    "cmp_undetermined": {"en": "undetermined", "uk": "не визначено"},
    "cmp_below": {
        "en": "{criterion} was first exceeded at {x}; the wheel derailed at {d}: the criterion "
              "flagged the danger {m} ({pct}) below the derailment ({lo} to {hi} from the ends "
              "of the brackets).",
        "uk": "{criterion}: уперше перевищено при {x}; колесо зійшло з рейки при {d}: критерій "
              "попередив про небезпеку на {m} ({pct}) нижче від значення сходу (від {lo} до "
              "{hi} за межами інтервалів)."},
    "cmp_below_at_low": {
        "en": "{criterion} was exceeded already at the lowest value, {low}; the wheel derailed "
              "at {d}: the criterion flagged the danger at least {m} ({pct}) below the "
              "derailment.",
        "uk": "{criterion}: перевищено вже при найменшому значенні {low}; колесо зійшло з "
              "рейки при {d}: критерій попередив про небезпеку щонайменше на {m} ({pct}) нижче "
              "від значення сходу."},
    "cmp_below_no_derailment": {
        "en": "{criterion} was first exceeded at {x}; the wheel did not derail up to {high}: "
              "the criterion flagged the danger at least {m} ({pct}) below the highest value "
              "searched.",
        "uk": "{criterion}: уперше перевищено при {x}; до {high} колесо з рейки не зійшло: "
              "критерій попередив про небезпеку щонайменше на {m} ({pct}) нижче від "
              "найбільшого значення пошуку."},
    "cmp_never": {
        "en": "NOT CONSERVATIVE: {criterion} was satisfied at every evaluated value up to "
              "{high}, while the wheel derailed at {d}: it never flagged the danger.",
        "uk": "НЕ КОНСЕРВАТИВНИЙ: {criterion} — критерій виконано за всіх оцінених значень до "
              "{high}, тоді як колесо зійшло з рейки при {d}: він жодного разу не попередив "
              "про небезпеку."},
    "cmp_above": {
        "en": "NOT CONSERVATIVE: {criterion} was first exceeded at {x}, above the derailment "
              "at {d}: it was satisfied where the wheel had already derailed.",
        "uk": "НЕ КОНСЕРВАТИВНИЙ: {criterion} — уперше перевищено при {x}, вище від сходу при "
              "{d}: критерій виконувався там, де колесо вже зійшло з рейки."},
    "cmp_satisfied_at_low": {
        "en": "NOT CONSERVATIVE: {criterion} was satisfied at the lowest value, {low}, where "
              "the wheel had already derailed: it did not flag the danger.",
        "uk": "НЕ КОНСЕРВАТИВНИЙ: {criterion} — критерій виконано при найменшому значенні "
              "{low}, де колесо вже зійшло з рейки: він не попередив про небезпеку."},
    "cmp_by_derailment": {
        "en": "NO MARGIN: {criterion} was satisfied at every evaluated value at which the wheel "
              "stayed on its rail; its violation at {u} is the derailment's own (a wheel off "
              "its rail), not its value's: it flagged no danger below the derailment ({d}) at "
              "this search's resolution.",
        "uk": "БЕЗ ЗАПАСУ: {criterion} — критерій виконано за всіх оцінених значень, за яких "
              "колесо залишалося на рейці; його порушення при {u} спричинене самим сходом "
              "(колесо поза рейкою), а не його значенням: нижче від сходу ({d}) він не "
              "попередив про небезпеку з роздільністю цього пошуку."},
    "cmp_exceeded_at_derailment": {
        "en": "NO MARGIN: {criterion} was satisfied at every evaluated value at which the wheel "
              "stayed on its rail and first exceeded in the run that derailed, at {u}: it "
              "flagged no danger below the derailment ({d}) at this search's resolution; a "
              "narrower tolerance would tell which comes first.",
        "uk": "БЕЗ ЗАПАСУ: {criterion} — критерій виконано за всіх оцінених значень, за яких "
              "колесо залишалося на рейці, а вперше перевищено в розрахунку зі сходом, при "
              "{u}: нижче від сходу ({d}) він не попередив про небезпеку з роздільністю цього "
              "пошуку; менший допуск покаже, що настає раніше."},
    "cmp_undetermined_at_derailment": {
        "en": "NO MARGIN: {criterion} was satisfied at every evaluated value at which the wheel "
              "stayed on its rail; at {u}, the run that derailed, it is undetermined "
              "({reason}): it flagged no danger below the derailment ({d}) at this search's "
              "resolution.",
        "uk": "БЕЗ ЗАПАСУ: {criterion} — критерій виконано за всіх оцінених значень, за яких "
              "колесо залишалося на рейці; при {u}, у розрахунку зі сходом, висновок не "
              "визначено ({reason}): нижче від сходу ({d}) він не попередив про небезпеку з "
              "роздільністю цього пошуку."},
    "cmp_overlap": {
        "en": "NO MARGIN: {criterion} was first not satisfied at {x}, the wheel derailed at "
              "{d}: the brackets overlap, which comes first is not resolved at this tolerance.",
        "uk": "БЕЗ ЗАПАСУ: {criterion} — уперше не виконано при {x}, колесо зійшло з рейки при "
              "{d}: інтервали перекриваються, що настає раніше, за цього допуску не визначено."},
    "cmp_derailed_undetermined": {
        "en": "UNDETERMINED: the derailment's own answer is undetermined ({reason}): nothing "
              "can be said of how conservative {criterion} was.",
        "uk": "НЕ ВИЗНАЧЕНО: відповідь щодо самого сходу не визначено ({reason}): про "
              "консервативність критерію «{criterion}» нічого сказати не можна."},
    "cmp_criterion_undetermined": {
        "en": "UNDETERMINED: the answer for {criterion} is undetermined ({reason}).",
        "uk": "НЕ ВИЗНАЧЕНО: відповідь для критерію «{criterion}» не визначено ({reason})."},
    "cmp_neither": {
        "en": "UNDETERMINED: neither was {criterion} exceeded nor did the wheel derail from "
              "{low} to {high}: widen the range.",
        "uk": "НЕ ВИЗНАЧЕНО: від {low} до {high} ні критерій «{criterion}» не перевищено, ні "
              "колесо не зійшло з рейки: розширте діапазон."},
    "cmp_both_at_low": {
        "en": "UNDETERMINED: {criterion} is exceeded and the wheel derails already at the "
              "lowest value, {low}: search again from a lower value.",
        "uk": "НЕ ВИЗНАЧЕНО: критерій «{criterion}» перевищено і колесо сходить з рейки вже "
              "при найменшому значенні {low}: повторіть пошук від меншого значення."},
    "cmp_ans_bracketed": {"en": "{criterion}: first violated at {x}.",
                          "uk": "{criterion}: уперше не виконано при {x}."},
    "cmp_ans_not_violated": {"en": "{criterion}: satisfied at every evaluated value from {low} "
                                   "to {high}.",
                             "uk": "{criterion}: виконано за всіх оцінених значень від {low} "
                                   "до {high}."},
    "cmp_ans_at_low": {"en": "{criterion}: violated already at the lowest value, {low}.",
                       "uk": "{criterion}: не виконано вже при найменшому значенні {low}."},
    "cmp_ans_undetermined": {"en": "{criterion}: UNDETERMINED ({reason}).",
                             "uk": "{criterion}: НЕ ВИЗНАЧЕНО ({reason})."},
    # -- curved track (simulate report; issue 14): the design geometry, the curves block ----
    "in_alignment": {"en": "Design geometry of the track (alignment)",
                     "uk": "Проєктна геометрія колії (план і підвищення)"},
    "al_note": {
        "en": "The sections of track.alignment in order, as resolved (docs/track.md, "
              "\"Curves\"): track position s from {start}; tangent track before the first "
              "section and after the last. A transition runs from the values of the section "
              "before to those of the section after (→): a clothoid with its curvature and "
              "cant linear along it, a Bloss transition with both following 3u² − 2u³. Cant "
              "base {base}.",
        "uk": "Ділянки track.alignment по порядку, у розв’язаному вигляді (docs/track.md, "
              "«Curves»): положення на колії s від {start}; до першої ділянки та після "
              "останньої колія пряма. Перехідна крива веде від значень попередньої ділянки до "
              "значень наступної (→): клотоїда — з лінійною зміною кривизни та підвищення "
              "вздовж неї, крива Блосса — з їхньою зміною за законом 3u² − 2u³. База "
              "підвищення {base}."},
    "cap_alignment": {"en": "Sections of the design geometry",
                      "uk": "Ділянки проєктної геометрії колії"},
    "col_section": {"en": "section", "uk": "ділянка"},
    "col_s_from_to": {"en": "s from – to", "uk": "s від – до"},
    "col_radius": {"en": "radius", "uk": "радіус"},
    "col_hand": {"en": "hand", "uk": "напрямок"},
    "col_cant": {"en": "cant", "uk": "підвищення"},
    "col_widening": {"en": "gauge widening", "uk": "розширення колії"},
    "al_tangent": {"en": "tangent", "uk": "пряма"},
    "al_curve": {"en": "circular curve", "uk": "кругова крива"},
    "al_transition": {"en": "transition ({shape})", "uk": "перехідна крива ({shape})"},
    "al_clothoid": {"en": "clothoid", "uk": "клотоїда"},
    "al_bloss": {"en": "Bloss", "uk": "Блосса"},
    "hand_left": {"en": "left", "uk": "ліворуч"},
    "hand_right": {"en": "right", "uk": "праворуч"},
    "fig_track_plan": {
        "en": "Track plan as run, from histories.csv: curvature κ (+ to the left), cant h "
              "(+ right rail higher: the same sign as κ where the outer rail is raised) and the "
              "unbalanced lateral acceleration a_u = v²κ − g h/b (+ cant deficiency) under the "
              "leading wheelset, against its track position; shaded: the circular curves "
              "(summary.json) and the transitions",
        "uk": "План колії, як його проїхано, за histories.csv: кривизна κ (+ ліворуч), "
              "підвищення h (+ права рейка вища: той самий знак, що й у κ, там, де піднято "
              "зовнішню рейку) і непогашене поперечне прискорення a_u = v²κ − g h/b (+ нестача "
              "підвищення) під передньою колісною парою залежно від її положення на колії; "
              "затінено кругові криві (summary.json) і перехідні криві"},
    "ax_curvature": {"en": "κ [1/km]", "uk": "κ [1/км]"},
    "ax_cant": {"en": "cant h [mm]", "uk": "підвищення h [мм]"},
    "ax_unbalanced": {"en": "a_u [m/s²]", "uk": "a_u [м/с²]"},
    "lg_circular": {"en": "circular curve", "uk": "кругова крива"},
    "lg_transition": {"en": "transition curve", "uk": "перехідна крива"},
    "lg_under_lead": {"en": "under {ws}", "uk": "під {ws}"},
    "lg_unbalanced_limit": {"en": "{value}: 1520 mm, passenger trains (informative)",
                            "uk": "{value}: колія 1520 мм, пасажирські поїзди (довідково)"},
    "r_curves": {"en": "4.3 Curves", "uk": "4.3 Криві"},
    "r_histories_curved": {"en": "4.4 Time histories", "uk": "4.4 Часові залежності"},
    "r_curves_note": {
        "en": "Per circular curve and wheelset, from summary.json's curves block: the "
              "quasi-static value, the 50 % percentile (median) over the samples where the "
              "wheelset is in the circular part of the curve (transitions excluded) within the "
              "stretch the criteria were evaluated on (after the run-in, before the first "
              "validity event), as EN 14363 (2016, 7.6) takes it, and the extreme over the "
              "same samples (the largest; the smallest for the inner wheel's load; the "
              "farthest from zero, with its sign, for ΣY, the lateral shift and the angle of "
              "attack). Signs "
              "(docs/glossary.md): ΣY + toward the centre of the curve; the lateral shift + "
              "toward the outer rail; the angle of attack + when the wheelset's leading side "
              "points to the outer rail; the unloading (Q0 − Q)/Q0 of the inner wheel, 1 when "
              "it lifts.",
        "uk": "Для кожної кругової кривої та колісної пари, за блоком curves файлу "
              "summary.json: квазістатичне значення — 50-відсотковий процентиль (медіана) за "
              "відліками, на яких колісна пара перебуває на круговій частині кривої (без "
              "перехідних кривих) у межах відрізка, на якому оцінювано критерії (після "
              "перехідної ділянки на початку розрахунку, до першої події, що виводить модель "
              "за межі застосовності), як його визначає EN 14363 (2016, 7.6), і екстремальне "
              "значення за тими самими відліками (найбільше; для навантаження внутрішнього "
              "колеса — найменше; для ΣY, поперечного зміщення та кута набігання — найдальше "
              "від нуля, з його знаком). Знаки "
              "(docs/glossary.md): ΣY + до центра кривої; поперечне зміщення + до зовнішньої "
              "рейки; кут набігання + коли передній бік колісної пари спрямований до зовнішньої "
              "рейки; розвантаження внутрішнього колеса (Q0 − Q)/Q0 дорівнює 1, коли колесо "
              "відривається."},
    "curve_title": {"en": "Curve {n}: {hand}, R = {radius}",
                    "uk": "Крива {n}: {hand}, R = {radius}"},
    "curve_stretch": {"en": "Circular part (track position)",
                      "uk": "Кругова частина (положення на колії)"},
    "curve_run": {"en": "Run through by the leading wheelset (evaluated)",
                  "uk": "Пройдено передньою колісною парою (оцінюваний відрізок)"},
    "curve_not_reached": {"en": "not reached", "uk": "не досягнуто"},
    "curve_radius": {"en": "Radius", "uk": "Радіус"},
    "curve_hand": {"en": "Hand; outer wheel", "uk": "Напрямок повороту; зовнішнє колесо"},
    "curve_hand_value": {"en": "{hand}; {outer} wheel", "uk": "{hand}; {outer} колесо"},
    "curve_cant": {"en": "Cant h", "uk": "Підвищення зовнішньої рейки h"},
    "curve_au": {"en": "Unbalanced lateral acceleration a_u = v²/R − g h/b",
                 "uk": "Непогашене поперечне прискорення a_u = v²/R − g h/b"},
    "curve_deficiency": {"en": "Cant deficiency a_u b/g (negative: cant excess)",
                         "uk": "Нестача підвищення a_u b/g (від’ємна: надлишок підвищення)"},
    "curve_limit": {"en": "a_u against {limit} (1520 mm, passenger trains)",
                    "uk": "a_u порівняно з {limit} (колія 1520 мм, пасажирські поїзди)"},
    "curve_limit_exceeded": {
        "en": "EXCEEDED — {status}: a limit of operation, not a safety criterion; source: "
              "{source}",
        "uk": "ПЕРЕВИЩЕНО — {status}: обмеження експлуатації, а не критерій безпеки; джерело: "
              "{source}"},
    "curve_limit_kept": {
        "en": "not exceeded — {status}: a limit of operation, not a safety criterion; source: "
              "{source}",
        "uk": "не перевищено — {status}: обмеження експлуатації, а не критерій безпеки; "
              "джерело: {source}"},
    "status_informative": {"en": "informative", "uk": "довідково"},
    "cap_curve": {"en": "Curve {n}: quasi-static (50 %) and extreme values per wheelset",
                  "uk": "Крива {n}: квазістатичні (50 %) та екстремальні значення для кожної "
                        "колісної пари"},
    "col_quantity": {"en": "quantity", "uk": "величина"},
    "col_qs": {"en": "50 % (median)", "uk": "50 % (медіана)"},
    "col_extreme": {"en": "extreme", "uk": "екстремум"},
    "cq_samples": {"en": "samples in the circular part", "uk": "відліків на круговій частині"},
    "cq_none": {"en": "no sample in the curve", "uk": "немає відліків у кривій"},
    "cq_guiding": {"en": "ΣY of the wheelset [{u}]", "uk": "ΣY колісної пари [{u}]"},
    "cq_yq": {"en": "Y/Q of the outer wheel (climbing sense)",
              "uk": "Y/Q зовнішнього колеса (у бік вкочування)"},
    "cq_q_outer": {"en": "Q of the outer wheel [{u}]", "uk": "Q зовнішнього колеса [{u}]"},
    "cq_q_inner": {"en": "Q of the inner wheel [{u}] (extreme: smallest)",
                   "uk": "Q внутрішнього колеса [{u}] (екстремум: найменше)"},
    "cq_unloading": {"en": "unloading of the inner wheel (Q0 − Q)/Q0",
                     "uk": "розвантаження внутрішнього колеса (Q0 − Q)/Q0"},
    "cq_shift": {"en": "lateral shift toward the outer rail [{u}]",
                 "uk": "поперечне зміщення до зовнішньої рейки [{u}]"},
    "cq_aoa": {"en": "angle of attack [{u}]", "uk": "кут набігання [{u}]"},
    "r_curve_shading": {
        "en": "Shaded in the plots below: blue where the wheelset of the panel runs through a "
              "circular curve, orange through a transition curve; in a panel of every "
              "wheelset, those of the leading wheelset {ws}.",
        "uk": "На рисунках нижче затінено: синім — де колісна пара панелі проходить кругову "
              "криву, помаранчевим — перехідну криву; на панелі з усіма колісними парами — "
              "для передньої колісної пари {ws}."},
    # -- wheel and rail profiles (contact.model: profile; docs/report.md) -------------------
    "pr_title": {"en": "Wheel and rail profiles", "uk": "Профілі коліс і рейок"},
    "pr_setup": {
        "en": "The contact is computed from the profiles below (contact.model: profile): gauge "
              "{gauge} measured {depth} below the top of rail, back-to-back distance {b2b}, "
              "rail inclination {incl}. The profiles are those the resolved case holds "
              "(contact.profiles.loaded), identified by the sha256 of their points.",
        "uk": "Контакт обчислено за наведеними нижче профілями (contact.model: profile): "
              "ширина колії {gauge}, виміряна на {depth} нижче верху головки рейки, відстань "
              "між внутрішніми гранями коліс {b2b}, підуклонка рейок {incl}. Профілі — ті, що "
              "містить розрахунковий випадок (contact.profiles.loaded), ідентифіковані sha256 "
              "їхніх точок."},
    "pr_default": {
        "en": "The case names no profiles: these are railforce's default for a {gauge} gauge, "
              "new wheels on new standard rails (contact.profiles.default; docs/case-format.md "
              "4.4.1). They are an assumption, not the wheels and rails of the case; a worn "
              "wheel or rail changes the contact.",
        "uk": "Профілі у розрахунковому випадку не задано: це типові профілі railforce для "
              "колії {gauge}, нові колеса на нових стандартних рейках (contact.profiles.default; "
              "docs/case-format.md 4.4.1). Це припущення, а не колеса й рейки цього випадку; "
              "зношене колесо чи рейка змінює контакт."},
    # -- the wheels on the rails at the key instant (profile contact; docs/report.md) --------
    "ki_title": {"en": "The wheels on the rails at the key instant",
                 "uk": "Колеса на рейках у ключовий момент"},
    "ki_text": {
        "en": "The instant of the largest raw Y/Q of the wheel that governs (Y/Q)2m, {ws} "
              "{side}: x = {x}, t = {time}. Both wheels of {ws} are drawn on their rails from "
              "the stored histories and the case's profiles: each wheel moved outward against "
              "its rail as the dynamics had it; past its flange's touch the rail head is drawn "
              "pressed aside by the flange's penetration (the elastic flange contact), with the "
              "wheel against it; the wheelset rolled as its tread contact puts it.",
        "uk": "Момент найбільшого необробленого Y/Q колеса, що визначає (Y/Q)2м, {ws} "
              "{side}: x = {x}, t = {time}. Обидва колеса {ws} показано на рейках за "
              "збереженими історіями та профілями випадку: кожне колесо зміщене назовні "
              "відносно своєї рейки так, як у динаміці; після дотику гребеня головку рейки "
              "показано відтиснутою на величину проникнення гребеня (пружний контакт гребеня), "
              "колесо притиснуте до неї; колісна пара нахилена так, як її ставить контакт "
              "поверхонь катання."},
    "ki_caption": {"en": "Wheelset {ws} on its rails at x = {x}: the key instant",
                   "uk": "Колісна пара {ws} на рейках при x = {x}: ключовий момент"},
    "ki_w": {"en": "outward {w}", "uk": "назовні {w}"},
    "ki_pen": {"en": "rail pressed aside {pen}", "uk": "рейку відтиснуто на {pen}"},
    "ki_gap": {"en": "flange gap {gap}", "uk": "зазор гребеня {gap}"},
    "ki_forces": {"en": "Y {y}, Q {q}, directing {d}\nY/Q {yq}",
                  "uk": "Y {y}, Q {q}, направляюча {d}\nY/Q {yq}"},
    "ki_fig_left": {"en": "left", "uk": "ліве"},
    "ki_fig_right": {"en": "right", "uk": "праве"},
    "ki_fig_x": {"en": "lateral from the rail's nominal position, outward [mm]",
                 "uk": "від номінального положення рейки, назовні [мм]"},
    "ki_fig_height": {"en": "height [mm]", "uk": "висота [мм]"},
    "ki_fig_title": {"en": "{side} wheel on its rail", "uk": "{side} колесо на своїй рейці"},
    "ki_fig_rail": {"en": "rail {name}", "uk": "рейка {name}"},
    "ki_fig_rail_nominal": {"en": "rail at its nominal position",
                            "uk": "рейка в номінальному положенні"},
    "ki_fig_wheel": {"en": "wheel {name}", "uk": "колесо {name}"},
    "ki_fig_tread": {"en": "tread contact", "uk": "контакт поверхні катання"},
    "ki_fig_flange": {"en": "flange point", "uk": "точка гребеня"},
    # -- the climbing wheel's cross-sections (contact.model: climb; docs/report.md) --------
    "cs_title": {"en": "The climbing wheel on its rail at the key instants",
                 "uk": "Колесо, що вкочується, на рейці в ключові моменти"},
    "cs_text": {
        "en": "The wheel that {why}: {ws} {side}. Both wheels of {ws} are drawn on their "
              "rails at the key instants of that wheel's climb, from the stored histories and "
              "the case's profiles: each wheel where its wheelset's lateral position, height "
              "and roll put it relative to its rail ({taken} taken off, as the climb "
              "contact sees it). The lift, the contact angle (the largest "
              "of the wheel's loaded contact points), Y, Q and Y/Q are the stored histories; "
              "the contact points are the loaded contact regions of the climb contact at the "
              "drawn state (their load centres without the normal damping: the histories "
              "hold no velocities). The wheelsets' coordinates are counted from their static "
              "state, which the run does not store: it is found again from the case, as the "
              "simulation finds it.",
        "uk": "Колесо, яке {why}: {ws} {side}. Обидва колеса {ws} показано на рейках у "
              "ключові моменти вкочування цього колеса за збереженими історіями та профілями "
              "випадку: кожне колесо там, де його ставлять поперечне положення, висота та "
              "нахил колісної пари відносно своєї рейки ({taken} вилучено, як їх бачить "
              "контактна модель вкочування). Підйом, кут контакту (найбільший "
              "серед навантажених точок контакту колеса), Y, Q та Y/Q є збереженими "
              "історіями; точки контакту — навантажені області контакту моделі вкочування "
              "в показаному стані (їхні центри навантаження без нормального демпфування: "
              "історії не містять швидкостей). Координати колісних пар відлічуються від "
              "їхнього статичного стану, який розрахунок не зберігає: його знайдено знову "
              "з випадку так само, як його знаходить розрахунок."},
    "cs_gif": {"en": "The animation of this wheel through its climb is {name} in the result "
                     "folder.",
               "uk": "Анімація вкочування цього колеса — файл {name} у теці результатів."},
    "cs_why_derailed": {"en": "derailed (its flange tip passed its rail's crown)",
                        "uk": "зійшло з рейки (вершина його гребеня перейшла верх головки "
                              "рейки)"},
    "cs_why_derailed_wheel_drop": {
        "en": "derailed (it fell off its rail into the track: its edge passed inside the "
              "rail's gauge point)",
        "uk": "зійшло з рейки (впало з рейки всередину колії: його край перейшов за робочу "
              "грань рейки)"},
    "cs_why_lift": {"en": "climbed highest (the largest lift of any wheel, {lift})",
                    "uk": "піднялося найвище (найбільший підйом серед усіх коліс, {lift})"},
    "cs_shift": {"en": "the rail's irregularity and its rail head's lateral deflection",
                 "uk": "нерівність рейки та поперечне відтиснення головки рейки"},
    "cs_no_shift": {"en": "the rail's irregularity", "uk": "нерівність рейки"},
    "cs_caption": {"en": "Wheelset {ws} on its rails at {what}: t = {time}, x = {x}",
                   "uk": "Колісна пара {ws} на рейках: {what}, t = {time}, x = {x}"},
    "cs_at_flange": {"en": "the flange's first contact at 45° or more",
                     "uk": "перший контакт гребеня під кутом 45° або більше"},
    "cs_at_angle": {"en": "the largest contact angle", "uk": "найбільший кут контакту"},
    "cs_at_lift": {"en": "the largest lift or drop", "uk": "найбільший підйом або опускання"},
    "cs_at_derailed": {"en": "the last output before the derailment",
                       "uk": "останній вихідний момент перед сходом"},
    "cs_at_end": {"en": "the end of the run", "uk": "кінець розрахунку"},
    "cs_note_lift": {"en": "lift {lift}, contact angle {angle}",
                     "uk": "підйом {lift}, кут контакту {angle}"},
    "cs_note_shift": {"en": "rail head shifted {shift}",
                      "uk": "головку рейки відтиснуто на {shift}"},
    "cs_fig_title": {"en": "{side} wheel on its rail", "uk": "{side} колесо на своїй рейці"},
    "cs_fig_x": {"en": "lateral from its rail's origin, toward the field side [mm]",
                 "uk": "від початку координат своєї рейки, назовні колії [мм]"},
    "cs_fig_height": {"en": "height [mm]", "uk": "висота [мм]"},
    "cs_fig_rail": {"en": "rail {name}", "uk": "рейка {name}"},
    "cs_fig_rail_static": {"en": "rail head at its static place",
                           "uk": "головка рейки в статичному положенні"},
    "cs_fig_wheel": {"en": "wheel {name}", "uk": "колесо {name}"},
    "cs_fig_points": {"en": "contact points", "uk": "точки контакту"},
    "pr_measured": {
        "en": "Measured profiles (profilometer files): {names}.",
        "uk": "Виміряні профілі (файли профілометра): {names}."},
    "pr_synthetic": {
        "en": "SYNTHETIC profiles, not measured: {names}. A synthetic profile is constructed "
              "(its source says how); it stands in for a measurement and the results rest on "
              "that construction.",
        "uk": "СИНТЕТИЧНІ профілі, не виміряні: {names}. Синтетичний профіль побудовано "
              "(як саме — зазначено в його джерелі); він замінює вимірювання, і результати "
              "спираються на цю побудову."},
    "cap_profiles_used": {"en": "Which profile each wheel and rail has",
                          "uk": "Профіль кожного колеса та рейки"},
    "cap_profiles": {"en": "The profiles: status, file, sha256 and source",
                     "uk": "Профілі: статус, файл, sha256 і джерело"},
    "pr_col_where": {"en": "wheelset / rails", "uk": "колісна пара / рейки"},
    "pr_col_left": {"en": "left", "uk": "ліве колесо / ліва рейка"},
    "pr_col_right": {"en": "right", "uk": "праве колесо / права рейка"},
    "pr_col_name": {"en": "profile", "uk": "профіль"},
    "pr_col_kind": {"en": "kind", "uk": "вид"},
    "pr_col_file": {"en": "file", "uk": "файл"},
    "pr_col_source": {"en": "source", "uk": "джерело"},
    "pr_rails": {"en": "rails", "uk": "рейки"},
    "pr_kind_wheel": {"en": "wheel", "uk": "колесо"},
    "pr_kind_rail": {"en": "rail", "uk": "рейка"},
    "pr_shipped": {"en": "shipped with railforce", "uk": "постачається з railforce"},
    "pr_status_measured": {"en": "measured", "uk": "виміряний"},
    "pr_status_synthetic": {"en": "SYNTHETIC (constructed, not measured)",
                            "uk": "СИНТЕТИЧНИЙ (побудований, не виміряний)"},
    "pr_status_standard-table": {"en": "standard (the standard's coordinates)",
                                 "uk": "стандартний (координати стандарту)"},
    "pr_status_built-from-dimensions": {
        "en": "standard, built from its published dimensions (some shapes assumed)",
        "uk": "стандартний, побудований за опублікованими розмірами (частину форм прийнято)"},
    "pr_geometry_t": {"en": "Contact geometry of wheelset {ws}",
                      "uk": "Геометрія контакту колісної пари {ws}"},
    "pr_pair": {"en": "Wheels {wl} (left) and {wr} (right) on rails {rl} and {rr}",
                "uk": "Колеса {wl} (ліве) і {wr} (праве) на рейках {rl} і {rr}"},
    "pr_table": {
        "en": "Rigid contact (railforce.contact.profile_geometry, computed from the profiles "
              "for this report) for lateral displacements up to ±{y}: the left wheel's contact "
              "reaches its flange (contact angle 45° or more) at y = {left}, the right wheel's "
              "at y = −{right}; Δr at y = 3 mm {dr}; contact angle of the centred wheelset "
              "{angle}.",
        "uk": "Жорсткий контакт (railforce.contact.profile_geometry, обчислено за профілями "
              "для цього звіту) для поперечних зміщень до ±{y}: контакт лівого колеса "
              "переходить на гребінь (кут контакту 45° і більше) при y = {left}, правого — при "
              "y = −{right}; Δr при y = 3 мм {dr}; кут контакту центрованої колісної пари "
              "{angle}."},
    "pr_no_touch": {"en": "(not within ±{y})", "uk": "(не в межах ±{y})"},
    "pr_no_table": {
        "en": "The contact geometry could not be computed within ±5 mm (a profile too short?).",
        "uk": "Геометрію контакту не вдалося обчислити в межах ±5 мм (закороткий профіль?)."},
    "fig_profile_points": {
        "en": "Wheelset {ws}: contact points on the profiles ({pair}), a line from the point "
              "on the wheel (drawn 12 mm higher) to its point on the rail for each lateral "
              "displacement of the wheelset (colour); dotted: second contact points",
        "uk": "Колісна пара {ws}: точки контакту на профілях ({pair}), лінія від точки на "
              "колесі (зображеному на 12 мм вище) до її точки на рейці для кожного поперечного "
              "зміщення колісної пари (колір); пунктир — другі точки контакту"},
    "fig_profile_geometry": {
        "en": "Wheelset {ws}: rolling radius difference Δr, contact angles and rolling radii "
              "against the wheelset's lateral displacement ({pair})",
        "uk": "Колісна пара {ws}: різниця радіусів кочення Δr, кути контакту та радіуси "
              "кочення залежно від поперечного зміщення колісної пари ({pair})"},
    "m_contact_profile": {
        "en": "Contact from the wheel and rail profiles (contact.model: profile; docs/model.md "
              "§4.2): per wheel a table against its lateral displacement gives the tread "
              "point's rolling radius, contact angle and Hertz ellipse, and the flange as an "
              "elastic contact point with its own angle, radius and ellipse; the profiles and "
              "their contact geometry are shown with the inputs. The vehicle file's "
              "conicities are not used.",
        "uk": "Контакт за профілями коліс і рейок (contact.model: profile; docs/model.md "
              "§4.2): для кожного колеса таблиця залежно від його поперечного зміщення дає "
              "радіус кочення, кут контакту та еліпс Герца точки на поверхні кочення, а "
              "гребінь — як пружну точку контакту з власними кутом, радіусом і еліпсом; "
              "профілі та геометрію їхнього контакту наведено разом із вхідними даними. "
              "Конусності з файлу екіпажу не використовуються."},
    # labels of the contact-geometry figures (railforce.contact.profile_geometry.FIGURE_TEXT)
    "pg_left": {"en": "left", "uk": "ліве"},
    "pg_right": {"en": "right", "uk": "праве"},
    "pg_rail": {"en": "rail {name}", "uk": "рейка {name}"},
    "pg_wheel": {"en": "wheel {name} (drawn {lift} mm higher)",
                 "uk": "колесо {name} (на {lift} мм вище)"},
    "pg_points_x": {"en": "lateral from the rail head's centre [mm]",
                    "uk": "від осі головки рейки [мм]"},
    "pg_height": {"en": "height [mm]", "uk": "висота [мм]"},
    "pg_points_title": {"en": "{side} wheel on its rail", "uk": "{side} колесо на рейці"},
    "pg_colorbar": {"en": "wheelset displacement y [mm] (left +)",
                    "uk": "зміщення пари y [мм] (ліворуч +)"},
    "pg_delta_r": {"en": "Δr = r_left − r_right [mm]", "uk": "Δr = r_лів − r_прав [мм]"},
    "pg_delta_r_line": {"en": "Δr (left − right)", "uk": "Δr (ліве − праве)"},
    "pg_angle": {"en": "contact angle [deg]", "uk": "кут контакту [град]"},
    "pg_second": {"en": "{side}, second point", "uk": "{side}, друга точка"},
    "pg_radius": {"en": "rolling radius − nominal [mm]",
                  "uk": "радіус кочення − номінальний [мм]"},
    "pg_y": {"en": "lateral displacement of the wheelset y [mm] (left positive)",
             "uk": "поперечне зміщення колісної пари y [мм] (ліворуч додатне)"},
    "pg_geometry_title": {"en": "Rigid contact geometry against the wheelset's displacement",
                          "uk": "Геометрія жорсткого контакту залежно від зміщення колісної "
                                "пари"},
    # -- where the flange-climb criteria disagree (railforce.report.criteria_table) ---------
    "cc_title": {"en": "Where the flange-climb criteria disagree",
                 "uk": "Де критерії сходження колеса з рейки розходяться"},
    "cc_note": {
        "en": "The governing result (worst wheel or axle) of each criterion against flange "
              "climb, side by side; ≠ marks a state that differs from the one of (Y/Q)2m, the "
              "criterion that decides the verdict. The informative ones do not decide it.",
        "uk": "Визначальний результат (найгірше колесо або вісь) кожного критерію проти "
              "вкочування гребеня, поруч; ≠ позначає стан, що відрізняється від стану "
              "(Y/Q)2м — критерію, який визначає висновок. Довідкові критерії його не "
              "визначають."},
    "cc_col_decides": {"en": "decides the verdict", "uk": "визначає висновок"},
    "cc_col_differs": {"en": "≠ (Y/Q)2m", "uk": "≠ (Y/Q)2м"},
    "cc_col_entered": {"en": "what entered the limit", "uk": "що увійшло до границі"},
    "cc_decides": {"en": "yes", "uk": "так"},
    "cc_informative": {"en": "no (informative)", "uk": "ні (довідково)"},
    "cc_disagree": {
        "en": "The criteria disagree: satisfied by {satisfied}; violated by {violated}.",
        "uk": "Критерії розходяться: виконано за {satisfied}; не виконано за {violated}."},
    "cc_agree_violated": {
        "en": "No criterion against flange climb is satisfied: those evaluated are violated.",
        "uk": "Жоден критерій проти вкочування гребеня не виконано: оцінені не виконано."},
    "cc_agree_satisfied": {"en": "Every criterion against flange climb is satisfied.",
                           "uk": "Усі критерії проти вкочування гребеня виконано."},
    "cc_open": {"en": "No criterion is violated; undetermined: {names}.",
                "uk": "Жоден критерій не порушено; не визначено: {names}."},
    "cc_nadal": {
        "en": "Nadal's limit {limit} with the flange angle β = {beta} ({basis}) and the flange "
              "friction μ = {mu} (the case's contact.friction_flange).",
        "uk": "Межа Надаля {limit} з кутом гребеня β = {beta} ({basis}) і коефіцієнтом тертя "
              "на гребені μ = {mu} (contact.friction_flange розрахункового випадку)."},
    "cc_basis_profile": {
        "en": "the profiles: the smallest flange contact angle of the case's wheels",
        "uk": "профілі: найменший кут контакту гребеня серед коліс випадку"},
    "cc_basis_file": {"en": "the vehicle file's wheel.flange_angle",
                      "uk": "wheel.flange_angle з файлу екіпажу"},
    "cc_radius_rule": {"en": "limit by the curve radius (EN 14363)",
                       "uk": "границя за радіусом кривої (EN 14363)"},
    "cc_fixed": {"en": "the case's fixed limit", "uk": "фіксована границя випадку"},
    "cc_duration": {"en": "held for {t}", "uk": "тривалість {t}"},
    "cc_aoa": {"en": "angle of attack {aoa}", "uk": "кут набігання {aoa}"},
    "cc_event": {"en": "decided by: {event}", "uk": "визначено подією: {event}"},
}

# units shown in the report, per language

class _CriterionTexts(Mapping):
    """The title and short label every criterion of :mod:`railforce.criteria.registry`
    carries, as ``crit_<name>`` and ``crit_short_<name>``: read from the registry when asked,
    so that the report names a criterion it was never told about by hand."""

    @staticmethod
    def _table() -> dict[str, dict[str, str]]:
        from railforce.criteria import registry

        return registry.texts()

    def __getitem__(self, key: str) -> dict[str, str]:
        return self._table()[key]

    def __iter__(self) -> Iterator[str]:
        return iter(self._table())

    def __len__(self) -> int:
        return len(self._table())


#: every text of the reports: the fixed ones above, then the criteria's own
#: The article mode (``model: article``, railforce/article.py) and the comparison of the
#: article's method with the physical model (railforce/report/article.py, issue 17).
_ARTICLE_TEXTS: dict[str, dict[str, str]] = {
    "art_title": {
        "en": "Article mode: the reference article's method, not a physical model",
        "uk": "Режим статті: метод статті-джерела, а не фізична модель"},
    "art_statement": {
        "en": "This run reproduces the method of the reference article (model: article): no "
              "flange force in the equations of motion, a conical tread (flange-side conicity "
              "= tread conicity {n}), the article's creep law without saturation, and the "
              "directing force by its Eq. (19) evaluated afterwards wherever |y_w − η| "
              "reaches the flange clearance. It is not railforce's physical model.",
        "uk": "Цей розрахунок відтворює метод статті-джерела (model: article): у рівняннях "
              "руху немає сили на гребені, поверхня кочення конічна (конусність за гребенем "
              "= конусності поверхні кочення {n}), закон кріпу статті без насичення, а "
              "напрямна сила обчислюється після розрахунку за рівнянням (19) статті скрізь, "
              "де |y_w − η| досягає зазору між гребенем і рейкою. Це не фізична модель "
              "railforce."},
    "art_validity": {
        "en": "The method is not valid once |y_w − η| exceeds the flange clearance ({clr}): "
              "the wheel then passes through the rail, which no force in its equations "
              "stops.",
        "uk": "Метод не чинний, щойно |y_w − η| перевищує зазор ({clr}): колесо тоді "
              "проходить крізь рейку, бо жодна сила в його рівняннях його не зупиняє."},
    "art_exceeded": {
        "en": "Here it does: the wheels pass up to {pen} through the gap ({ws}, {side} wheel). "
              "These forces describe no physical run.",
        "uk": "Тут так і є: колеса проходять до {pen} крізь зазор ({ws}, {side} колесо). Ці "
              "сили не описують жодного фізичного руху."},
    "art_within": {
        "en": "Here |y_w − η| stayed within the flange clearance over the evaluated stretch.",
        "uk": "Тут |y_w − η| на оцінюваній ділянці не виходило за межі зазору."},
    "art_verdict": {
        "en": "The criteria of this report are evaluated on the forces of the article's "
              "method and are informative only: the verdict is undetermined for that reason. "
              "The physical verdict is that of the same case with model: physical "
              "('railforce compare-article' puts both side by side).",
        "uk": "Критерії цього звіту обчислено за силами методу статті, вони мають лише "
              "довідковий характер: з цієї причини висновок невизначений. Фізичний висновок "
              "дає той самий випадок з model: physical ('railforce compare-article' наводить "
              "обидва поруч)."},
    "art_table": {
        "en": "The article's quantities per wheelset, over the evaluated stretch (maxima of "
              "absolute values; Eq. (19) as the article appears to apply it: the frame force "
              "and the creep forces on the wheelset added toward the flanging rail).",
        "uk": "Величини статті для кожної колісної пари на оцінюваній ділянці (максимуми "
              "модулів; рівняння (19) так, як його, вочевидь, застосовує стаття: рамна сила "
              "і сили кріпу на колісну пару додаються в бік рейки, на яку набігає гребінь)."},
    "art_col_ws": {"en": "Wheelset", "uk": "Колісна пара"},
    "art_col_frame": {"en": "Frame force (3)", "uk": "Рамна сила (3)"},
    "art_col_creep_wheel": {"en": "Lateral creep force, left / right wheel",
                            "uk": "Поперечна сила кріпу, ліве / праве колесо"},
    "art_col_creep_ws": {"en": "Lateral creep force, wheelset (sum)",
                         "uk": "Поперечна сила кріпу, колісна пара (сума)"},
    "art_col_eq19": {"en": "Directing force, Eq. (19) as in the article",
                     "uk": "Напрямна сила, рівняння (19) як у статті"},
    "art_col_eq19_rf": {"en": "Eq. (19), railforce's reading",
                        "uk": "Рівняння (19) у прочитанні railforce"},
    "art_col_pen": {"en": "Through the gap", "uk": "Крізь зазор"},
    # -- the comparison (railforce compare-article)
    "cmp_doc_title": {
        "en": "The reference article's method beside the physical model",
        "uk": "Метод статті-джерела поруч із фізичною моделлю"},
    "cmp_intro": {
        "en": "One case, computed twice by railforce {version}: by its physical model (the "
              "flange contact in the equations of motion: the rail, {k} laterally, stops the "
              "wheel at the clearance and pushes it back; flange-side conicity {n1}) and by "
              "the reference article's method (model: article: no flange force in the "
              "equations, a conical tread, the article's creep law without saturation, "
              "the directing force by Eq. (19) afterwards). Everything else is the same case.",
        "uk": "Один випадок, розрахований railforce {version} двічі: фізичною моделлю "
              "(контакт гребеня в рівняннях руху: рейка жорсткістю {k} у поперечному "
              "напрямку зупиняє колесо на межі зазору і відштовхує його; конусність за "
              "гребенем {n1}) і методом статті-джерела (model: article: у рівняннях немає "
              "сили на гребені, поверхня кочення конічна, закон кріпу статті без насичення, "
              "напрямна сила — за рівнянням (19) після розрахунку). Усе інше — той самий "
              "випадок."},
    "cmp_sec_table": {"en": "The two models side by side", "uk": "Дві моделі поруч"},
    "cmp_col_quantity": {"en": "Quantity", "uk": "Величина"},
    "cmp_col_article": {"en": "Article's method", "uk": "Метод статті"},
    "cmp_col_physical": {"en": "Physical model", "uk": "Фізична модель"},
    "cmp_col_ratio": {"en": "Physical / article", "uk": "Фізична / стаття"},
    "cmp_table_note": {
        "en": "Maxima of absolute values over the evaluated stretch (after the run-in). The "
              "article's directing force is its Eq. (19) as the article appears to apply it; "
              "the physical one is the flange normal force the model computed.",
        "uk": "Максимуми модулів на оцінюваній ділянці (після розгону). Напрямна сила статті "
              "— її рівняння (19) так, як його, вочевидь, застосовує стаття; фізична — "
              "нормальна сила на гребені, обчислена моделлю."},
    "cmp_row_frame": {"en": "{ws}: frame force (3)", "uk": "{ws}: рамна сила (3)"},
    "cmp_row_creep_wheel": {"en": "{ws}: lateral creep force, larger wheel",
                            "uk": "{ws}: поперечна сила кріпу, більше з коліс"},
    "cmp_row_creep_ws": {"en": "{ws}: lateral creep force, wheelset (sum of both wheels)",
                         "uk": "{ws}: поперечна сила кріпу, колісна пара (сума двох коліс)"},
    "cmp_row_directing": {"en": "{ws}: directing force", "uk": "{ws}: напрямна сила"},
    "cmp_row_displacement": {"en": "{ws}: largest |y_w − η| (clearance {clr})",
                             "uk": "{ws}: найбільше |y_w − η| (зазор {clr})"},
    "cmp_row_contact": {"en": "{ws}: share of samples at or beyond the clearance",
                        "uk": "{ws}: частка відліків на межі зазору або за нею"},
    "cmp_row_verdict": {"en": "Verdict", "uk": "Висновок"},
    "cmp_verdict_article": {"en": "none (informative only: not a physical model)",
                            "uk": "немає (лише довідково: не фізична модель)"},
    "cmp_sec_why": {"en": "What the article's method leaves out",
                    "uk": "Чого не враховує метод статті"},
    "cmp_why": {
        "en": "Without a flange force in its equations, the article's wheelsets are not "
              "stopped at the clearance: here they pass up to {pen} through the {clr} gap "
              "({where}). In the physical model the rail stops them there, and the force it "
              "takes is carried through the primary suspension to the frame and through the "
              "creep forces to the treads: on the leading wheelset the frame force is "
              "{ratio_frame} and the directing force {ratio_dir} of the article method's. "
              "The article's Eq. (19) adds the frame force and the creep forces, which in a "
              "wheelset's balance without a flange force net out; railforce's reading of "
              "the same equation gives {eq19_rf} on the leading wheelset.",
        "uk": "Без сили на гребені в рівняннях колісні пари статті не зупиняються на межі "
              "зазору: тут вони проходять до {pen} крізь зазор {clr} ({where}). У фізичній "
              "моделі рейка зупиняє їх там, а сила, яку вона сприймає, передається через "
              "буксове підвішування на раму і через сили кріпу на поверхні кочення: на "
              "передній колісній парі рамна сила становить {ratio_frame}, а напрямна сила "
              "{ratio_dir} від значень методу статті. Рівняння (19) статті додає рамну силу "
              "і сили кріпу, які в рівновазі колісної пари без сили на гребені взаємно "
              "компенсуються; прочитання того самого рівняння в railforce дає {eq19_rf} на "
              "передній колісній парі."},
    "cmp_why_within": {
        "en": "Here the article's wheelsets stayed within the clearance: without flange "
              "contact the two models differ only by the flange-side conicity and the creep "
              "saturation of the physical case, if any.",
        "uk": "Тут колісні пари статті не виходили за межі зазору: без контакту гребеня "
              "моделі відрізняються лише конусністю за гребенем і насиченням кріпу "
              "фізичного випадку, якщо воно є."},
    "cmp_folders": {"en": "Result folders: physical model {phys}; article's method {art}.",
                    "uk": "Теки результатів: фізична модель {phys}; метод статті {art}."},
    "cmp_command": {"en": "Produced by: {command}", "uk": "Створено командою: {command}"},
}

TEXTS: Mapping[str, dict[str, str]] = ChainMap(_FIXED_TEXTS, _ARTICLE_TEXTS, _CriterionTexts())

UNITS: dict[str, dict[str, str]] = {
    "kN": {"en": "kN", "uk": "кН"}, "N": {"en": "N", "uk": "Н"}, "MN": {"en": "MN", "uk": "МН"},
    "m": {"en": "m", "uk": "м"}, "mm": {"en": "mm", "uk": "мм"}, "cm": {"en": "cm", "uk": "см"},
    "km": {"en": "km", "uk": "км"},
    "s": {"en": "s", "uk": "с"}, "ms": {"en": "ms", "uk": "мс"}, "Hz": {"en": "Hz", "uk": "Гц"},
    "m/s": {"en": "m/s", "uk": "м/с"}, "km/h": {"en": "km/h", "uk": "км/год"},
    "kg": {"en": "kg", "uk": "кг"}, "t": {"en": "t", "uk": "т"},
    "kg m2": {"en": "kg m²", "uk": "кг·м²"}, "t m2": {"en": "t m²", "uk": "т·м²"},
    "N/m": {"en": "N/m", "uk": "Н/м"}, "kN/m": {"en": "kN/m", "uk": "кН/м"},
    "MN/m": {"en": "MN/m", "uk": "МН/м"}, "N/mm": {"en": "N/mm", "uk": "Н/мм"},
    "kN/mm": {"en": "kN/mm", "uk": "кН/мм"},
    "N s/m": {"en": "N s/m", "uk": "Н·с/м"}, "kN s/m": {"en": "kN s/m", "uk": "кН·с/м"},
    "N m/rad": {"en": "N m/rad", "uk": "Н·м/рад"}, "kN m/rad": {"en": "kN m/rad",
                                                                "uk": "кН·м/рад"},
    "MN m/rad": {"en": "MN m/rad", "uk": "МН·м/рад"},
    "MPa": {"en": "MPa", "uk": "МПа"}, "GPa": {"en": "GPa", "uk": "ГПа"},
    "N m s/rad": {"en": "N m s/rad", "uk": "Н·м·с/рад"},
    "kN m s/rad": {"en": "kN m s/rad", "uk": "кН·м·с/рад"},
    "m/s2": {"en": "m/s²", "uk": "м/с²"}, "1/km": {"en": "1/km", "uk": "1/км"},
    "mrad": {"en": "mrad", "uk": "мрад"},
    "deg": {"en": "°", "uk": "°"}, "rad": {"en": "rad", "uk": "рад"}, "-": {"en": "", "uk": ""},
}


def placeholders(text: str) -> set[str]:
    """The ``{names}`` a text expects."""
    return {name for _, name, _, _ in string.Formatter().parse(text) if name}


@dataclass(frozen=True)
class Lang:
    """Texts and number formats of one report language (``"en"`` or ``"uk"``)."""

    code: str

    def __post_init__(self) -> None:
        if self.code not in LANGUAGES:
            raise ValueError(f"report language must be one of {', '.join(LANGUAGES)}, "
                             f"got {self.code!r}")

    # -- texts
    def t(self, key: str, **values: object) -> str:
        """The text ``key`` in this language, with ``values`` filled in."""
        text = TEXTS[key][self.code]
        return text.format(**values) if values else text

    def unit(self, unit: str) -> str:
        """A unit symbol in this language (``"kN"`` -> ``"кН"``)."""
        return UNITS[unit][self.code] if unit in UNITS else unit

    # -- numbers
    def num(self, value: float | None, decimals: int = 2, *, sign: bool = False,
            grouping: bool = True) -> str:
        """A number with ``decimals`` digits after the point, in this language's notation.

        ``None`` and NaN give an en dash; infinities ``∞``.
        """
        if value is None or (isinstance(value, float) and math.isnan(value)):
            return "–"
        if math.isinf(value):
            return ("+∞" if sign else "∞") if value > 0 else "-∞"
        grouping = grouping and abs(value) >= 10_000  # 4-digit numbers stay whole (ISO 80000)
        text = f"{value:{'+' if sign else ''}{',' if grouping else ''}.{decimals}f}"
        if text.lstrip("+-").strip("0.,") == "" and text.startswith("-"):
            text = text[1:]  # no "-0.00"
        if self.code == "uk":
            text = text.replace(",", NNBSP).replace(".", ",")
        return text

    def sig(self, value: float | None, digits: int = 4) -> str:
        """A number to ``digits`` significant digits (no exponent between 1e-4 and 1e9)."""
        if value is None or not math.isfinite(value):
            return self.num(value)
        if value == 0:
            return self.num(0.0, 0)
        exp = math.floor(math.log10(abs(value)))
        if -4 <= exp < 9:
            return self.num(value, max(0, digits - 1 - exp))
        mant = value / 10 ** exp
        return f"{self.num(mant, digits - 1)}·10{str(exp).translate(_SUPERSCRIPT)}"

    def qty(self, value: float | None, unit: str, decimals: int = 2) -> str:
        """``value`` and its unit, joined by a no-break space: ``12.75 kN``."""
        u = self.unit(unit)
        text = self.num(value, decimals)
        if not u:
            return text
        return f"{text}{u}" if u == "°" else f"{text}{NBSP}{u}"

    def sqty(self, value: float | None, unit: str, digits: int = 4) -> str:
        """As :meth:`qty`, to ``digits`` significant digits."""
        u = self.unit(unit)
        text = self.sig(value, digits)
        if not u:
            return text
        return f"{text}{u}" if u == "°" else f"{text}{NBSP}{u}"

    def pct(self, fraction: float | None, decimals: int = 1, *, sign: bool = False) -> str:
        """A fraction as a percentage: ``0.43`` -> ``43.0 %``."""
        if fraction is None or not math.isfinite(fraction):
            return self.num(None if fraction is None else fraction * 100)
        return f"{self.num(fraction * 100, decimals, sign=sign)}{NBSP}%"

    def date(self, day: _date) -> str:
        """``2025-12-13`` in English (ISO 8601), ``13.12.2025`` in Ukrainian."""
        return day.isoformat() if self.code == "en" else day.strftime("%d.%m.%Y")

    def join(self, items: list[str]) -> str:
        """``a, b and c`` / ``a, b і c``."""
        items = list(items)
        if len(items) <= 1:
            return "".join(items)
        word = " and " if self.code == "en" else " і "
        return ", ".join(items[:-1]) + word + items[-1]


#: Ukrainian for the effects of :data:`railforce.forces.FORMULA_TERMS` (keyed by the English
#: text of the library); an effect missing here is shown in English.
EFFECTS_UK: dict[str, str] = {
    "lateral creep forces Y_f1, Y_f2": "поперечні сили крипу Y_f1, Y_f2",
    "inclination of N_d to the vertical (gamma_1)": "нахил N_d до вертикалі (γ_1)",
    "wheelset lateral inertia (m y'')": "поперечна інерція колісної пари (m y'')",
    "conicity of the non-flanging wheel (gamma_2): lateral part of its tread reaction":
        "конусність ненабігаючого колеса (γ_2): поперечна складова його реакції на поверхні "
        "кочення",
    "unloading of the non-flanging wheel by the vertical part of N_d (xi)":
        "розвантаження ненабігаючого колеса вертикальною складовою N_d (ξ)",
    "spin creep and the angle of attack (contact-point lead)":
        "спін-крип і кут набігання (винесення точки контакту)",
    "lateral part of the flanging wheel's own tread reaction (Q tan delta, large near the "
    "flange root)":
        "поперечна складова власної реакції набігаючого колеса на поверхні кочення "
        "(Q tg δ, велика біля основи гребеня)",
}


def effect(text: str, lang: Lang) -> str:
    """An effect a formula neglects, in the report's language."""
    return EFFECTS_UK.get(text, text) if lang.code == "uk" else text
