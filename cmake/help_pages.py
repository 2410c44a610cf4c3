#!/usr/bin/env python3
"""Writes bench_mpi's man page and bash completion from the program's own --help.

The commands come from what `bench_mpi --help` lists under "Subcommands:" (and so on down), so a
new subcommand appears in both with no change here. The [benchmark] keys that bench_mpi adds to
OMPL.app's come from their table in docs/jobs.md, the one place they are described.

    help_pages.py --program build/bench_mpi --job-keys docs/jobs.md \
        --man bench_mpi.1 --bash-completion bench_mpi.bash
"""

import argparse
import re
import subprocess
import sys
from dataclasses import dataclass, field


@dataclass
class Entry:
    """One line of a help section: an option, a positional or a subcommand."""

    names: list  # "-h", "--help"; or the positional's or subcommand's name
    value: str  # what the option takes ("PREFIX", "roundrobin|ompl"), empty for a flag
    repeats: bool  # "..." after it
    lines: list  # the description, as the program breaks it


@dataclass
class Command:
    words: list  # [] for bench_mpi itself, ["check"] for bench_mpi check
    description: str = ""
    usage: list = field(default_factory=list)
    positionals: list = field(default_factory=list)
    options: list = field(default_factory=list)
    subcommands: list = field(default_factory=list)
    footer: list = field(default_factory=list)
    children: list = field(default_factory=list)


SECTION = re.compile(r"^([A-Z][a-z]+):$")
SECTIONS = {"Positionals": "positionals", "Options": "options", "Subcommands": "subcommands"}


def parse_entry(line):
    text = line.strip()
    head, *description = re.split(r"\s{2,}", text, maxsplit=1)
    words = head.split(" ")
    repeats = words[-1] == "..."
    if repeats:
        words.pop()
    if words[0].startswith("-"):
        names, value = words[0].split(","), " ".join(words[1:])
    else:
        names, value = [words[0]], ""
    return Entry(names, value, repeats, description)


def parse_help(words, text):
    """CLI11's help: description, Usage: lines, sections of entries, then the footer."""
    command = Command(words)
    lines = text.rstrip("\n").split("\n")
    command.description = lines[0]
    section = None
    for line in lines[1:]:
        if line.startswith("Usage: "):
            command.usage.append(line[len("Usage: "):])
            section = "usage"
        elif section == "usage" and line.startswith(" ") and line.strip():
            command.usage.append(line.strip())
        elif SECTION.match(line) and SECTION.match(line).group(1) in SECTIONS:
            section = SECTIONS[SECTION.match(line).group(1)]
        elif not line.strip():
            if section == "footer":
                command.footer.append("")
            else:
                section = None
        elif section in SECTIONS.values() and line.startswith("   "):
            getattr(command, section)[-1].lines.append(line.strip())
        elif section in SECTIONS.values() and line.startswith("  "):
            getattr(command, section).append(parse_entry(line))
        else:
            section = "footer"
            command.footer.append(line)
    while command.footer and not command.footer[-1]:
        command.footer.pop()
    if not command.usage or not command.options:
        sys.exit(f"help_pages.py: no usage or options in the help of {' '.join(words) or 'bench_mpi'}")
    return command


def read_commands(program, words=()):
    def run(arguments):
        done = subprocess.run([program, *arguments], capture_output=True, text=True)
        if done.returncode != 0:
            sys.exit(f"help_pages.py: '{program} {' '.join(arguments)}' failed:\n{done.stderr}")
        return done.stdout

    command = parse_help(list(words), run([*words, "--help"]))
    for subcommand in command.subcommands:
        command.children.append(read_commands(program, (*words, subcommand.names[0])))
    return command


def job_keys(markdown_path):
    """The rows of the table after "bench_mpi adds ... `[benchmark]` keys" in docs/jobs.md."""
    with open(markdown_path, encoding="utf-8") as markdown:
        lines = markdown.read().split("\n")
    start = next((i for i, line in enumerate(lines)
                  if re.match(r"bench_mpi adds .*`\[benchmark\]` keys", line)), None)
    if start is None:
        sys.exit(f"help_pages.py: {markdown_path} has no line 'bench_mpi adds ... `[benchmark]` keys'")
    table = []
    for line in lines[start + 1:]:
        if not line.strip() and not table:
            continue
        if not line.startswith("|"):
            break
        table.append([cell.strip() for cell in line.strip().strip("|").split("|")])
    rows = table[2:]  # after the header and its |---| line
    if not rows:
        sys.exit(f"help_pages.py: no table of keys after line {start + 1} of {markdown_path}")
    return rows


# ---- the man page ---------------------------------------------------------------------------


def roff(text):
    text = text.replace("\\", "\\e").replace("-", "\\-")
    return "\\&" + text if text[:1] in (".", "'") else text


def roff_markdown(text):
    """A table cell of docs/jobs.md: `code` in bold, [text](link) as text."""
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)
    parts = re.split(r"`([^`]*)`", text)
    return "".join(roff(part) if i % 2 == 0 else f"\\fB{roff(part)}\\fR"
                   for i, part in enumerate(parts))


def roff_entry(entry, positional):
    if positional:
        tag = f"\\fI{roff(entry.names[0])}\\fR"
    else:
        tag = ", ".join(f"\\fB{roff(name)}\\fR" for name in entry.names)
        if entry.value:
            tag += f" \\fI{roff(entry.value)}\\fR"
    if entry.repeats:
        tag += " ..."
    return [".TP", tag, *"\n.br\n".join(roff(line) for line in entry.lines).split("\n")]


def split_footer(footer):
    """A footer's text before its 'Exit status:' line, and the statuses as (number, meaning)."""
    start = next((i for i, line in enumerate(footer) if line.startswith("Exit status: ")),
                 len(footer))
    note = " ".join(line for line in footer[:start] if line)
    text = " ".join(line for line in footer[start:] if line)[len("Exit status: "):]
    statuses = [status.partition(" ")[::2] for status in re.split(r";\s+(?=\d+\s)", text)
                if status]
    return note, statuses


def roff_exit_status(statuses):
    out = []
    for number, meaning in statuses:
        out += [".TP", f"\\fB{number}\\fR", roff(meaning.rstrip("."))]
    return out


def roff_arguments(command):
    out = []
    for entry in command.positionals:
        out += roff_entry(entry, True)
    for entry in command.options:
        out += roff_entry(entry, False)
    return out


def all_commands(command):
    yield command
    for child in command.children:
        yield from all_commands(child)


def man_page(top, version, keys):
    out = [
        '.\\" Generated by cmake/help_pages.py from bench_mpi --help and docs/jobs.md.',
        f'.TH BENCH_MPI 1 "" "{roff(version)}" "User Commands"',
        ".SH NAME",
        f"bench_mpi \\- {roff(top.description)}",
        ".SH SYNOPSIS",
        ".nf",
    ]
    for command in all_commands(top):
        out += [roff(line) for line in command.usage]
    out += [".fi", ".SH OPTIONS"]
    out += roff_arguments(top)
    out += [".SH COMMANDS"]
    for command in list(all_commands(top))[1:]:
        name = "bench_mpi " + " ".join(command.words)
        out += [f".SS {roff(name)}", roff(command.description), ".PP", ".nf"]
        out += [roff(line) for line in command.usage]
        out += [".fi"]
        out += roff_arguments(command)
        note, statuses = split_footer(command.footer)
        if note:
            out += [".PP", roff(note)]
        if statuses:
            out += [".PP", "Exit status:", ".RS"] + roff_exit_status(statuses) + [".RE"]
    out += [
        ".SH JOB KEYS",
        "A job is an OMPL.app benchmark .cfg file, with the same keys and meaning.",
        "bench_mpi adds these keys to its \\fB[benchmark]\\fR section:",
    ]
    for key, meaning, *rest in keys:
        out += [".TP", roff_markdown(key), roff_markdown(meaning)]
        if rest:
            out += [".br", "Default: " + roff_markdown(rest[0]) + "."]
    note, statuses = split_footer(top.footer)
    if note:
        out += [".SH NOTES", roff(note)]
    out += [".SH EXIT STATUS"] + roff_exit_status(statuses)
    out += [
        ".SH FILES",
        ".TP",
        "\\fIPREFIX\\fR/share/bench_mpi/jobs",
        "ready\\-to\\-run jobs with their meshes, and the example planner plugin",
        ".TP",
        "\\fIPREFIX\\fR/share/bench_mpi/cluster",
        "batch scheduler scripts (Slurm, PBS, LSF)",
        ".TP",
        "\\fIPREFIX\\fR/share/doc/bench_mpi",
        "the reference documentation",
        ".SH SEE ALSO",
        "\\fBmpirun\\fR(1), \\fBompl_benchmark_statistics\\fR(1)",
    ]
    return "\n".join(out) + "\n"


# ---- the bash completion --------------------------------------------------------------------


ANY_FILE = ""


def files_named(name):
    """What files a value or positional names: JOB.cfg and BASE.db their extension, DB and LOG
    .db and .log files, FILE, PATH and PREFIX any file (ANY_FILE); None for no file (NAME)."""
    match = re.search(r"\.([A-Za-z0-9]+)$", name)
    if match:
        return match.group(1)
    if name in ("FILE", "PATH", "PREFIX"):
        return ANY_FILE
    return {"DB": "db", "LOG": "log"}.get(name)


def value_completion(value):
    """The bash words that complete an option's value, or None."""
    if "|" in value:
        return f'COMPREPLY=($(compgen -W "{" ".join(value.split("|"))}" -- "$cur"))'
    files = files_named(value)
    return None if files is None else f"_bench_mpi_files {files}".rstrip()


def bash_completion(top):
    """A completion function for the commands one level deep (bench_mpi has no deeper ones)."""
    commands = [top, *top.children]
    lines = [
        "# bash completion for bench_mpi. Generated by cmake/help_pages.py from bench_mpi --help.",
        "",
        "# _bench_mpi_files [EXTENSION...]: the files under $cur (only those with one of the",
        "# extensions, and the folders, when some are given).",
        "_bench_mpi_files() {",
        '    local IFS=$\'\\n\' extension',
        "    compopt -o filenames 2>/dev/null",
        '    if [ $# -eq 0 ]; then',
        '        COMPREPLY+=($(compgen -f -- "$cur"))',
        "        return",
        "    fi",
        '    COMPREPLY+=($(compgen -d -- "$cur"))',
        '    for extension in "$@"; do',
        '        COMPREPLY+=($(compgen -f -X "!*.$extension" -- "$cur"))',
        "    done",
        "}",
        "",
        "_bench_mpi() {",
        "    local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD - 1]}",
        "    # --order=ompl: bash splits at '=', the option is the word before it.",
        '    if [ "$prev" = "=" ]; then prev=${COMP_WORDS[COMP_CWORD - 2]}; fi',
        '    [ "$cur" != "=" ] || cur=""',
        "    COMPREPLY=()",
        '    local command="" i',
        "    for ((i = 1; i < COMP_CWORD; i++)); do",
        '        case "${COMP_WORDS[i]}" in',
    ]
    if top.children:
        lines += [
            f"            {'|'.join(child.words[0] for child in top.children)})",
            '                command=${COMP_WORDS[i]}',
            "                break",
            "                ;;",
        ]
    lines += [
        "        esac",
        "    done",
        '    case "$command $prev" in',
    ]
    for command in commands:
        for option in command.options:
            if option.value:
                patterns = "|".join(f'"{" ".join(command.words)} {name}"' for name in option.names)
                completion = value_completion(option.value)
                lines += [f"        {patterns})"]
                lines += [f"            {completion}"] if completion else []
                lines += ["            return", "            ;;"]
    lines += ["    esac", '    case "$command" in']
    for command in commands:
        options = sorted({name for option in command.options for name in option.names})
        words = [child.words[-1] for child in command.children]
        extensions = {files_named(p.names[0]) for p in command.positionals} - {None}
        if ANY_FILE in extensions:
            extensions = {ANY_FILE}
        lines += [f'        "{" ".join(command.words)}")']
        lines += ['            if [[ $cur == -* ]]; then',
                  f'                COMPREPLY=($(compgen -W "{" ".join(options)}" -- "$cur"))',
                  "                return",
                  "            fi"]
        if words:
            lines += [f'            COMPREPLY=($(compgen -W "{" ".join(words)}" -- "$cur"))']
        if extensions:
            lines += [f"            _bench_mpi_files {' '.join(sorted(extensions))}".rstrip()]
        lines += ["            ;;"]
    lines += ["    esac", "}", "complete -F _bench_mpi bench_mpi"]
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--program", required=True, help="the bench_mpi executable")
    parser.add_argument("--job-keys", required=True, help="docs/jobs.md")
    parser.add_argument("--man", required=True, help="the man page to write")
    parser.add_argument("--bash-completion", required=True, help="the completion to write")
    arguments = parser.parse_args()

    top = read_commands(arguments.program)
    version = subprocess.run([arguments.program, "--version"], capture_output=True, text=True,
                             check=True).stdout.split(" (")[0].strip()
    with open(arguments.man, "w", encoding="utf-8") as out:
        out.write(man_page(top, version, job_keys(arguments.job_keys)))
    with open(arguments.bash_completion, "w", encoding="utf-8") as out:
        out.write(bash_completion(top))


if __name__ == "__main__":
    main()
