/* The control-language grammar: the one table of command words, their arguments and options, the
 * synopsis, summary and help text. The parser, the help command, tab completion in artss-cli and
 * (later) the web console all read this table, and docs/control-language.md has one heading per
 * word (a unit test checks that), so adding a command is adding a row here. */
#include "ctl/cl.h"

#include <strings.h>

/* Ranges are the documented limits of the control language (docs/control-language.md). */
static const struct cl_verbspec grammar[] = {
    {
        .word = "status",
        .verb = CL_STATUS,
        .synopsis = "status",
        .summary = "show the simulator state, simulation time and speed",
        .help = "Shows the simulator state (whether a scenario is loaded, running or paused), "
                "the scenario name, the simulation time (UTC and seconds from the scenario "
                "epoch) and the speed.",
    },
    {
        .word = "init",
        .verb = CL_INIT,
        .synopsis = "init [SCENARIO]",
        .summary = "load a scenario and set the simulation to its initial state (paused)",
        .help = "Loads SCENARIO (a scenario name from data/scenarios/ or a file path; the "
                "scenario given on the artss command line when left out), builds the "
                "spacecraft, its models and the data pool, and sets simulation time to the "
                "scenario epoch. The simulation stays paused until 'start'. Forced telemetry "
                "is dropped; watches stay. Without SCENARIO, the --set overrides "
                "of the artss command line apply again; a scenario named explicitly loads "
                "as its files say. In a fleet, 'init NAME:' (a spacecraft's fleet name and a "
                "colon) restarts that spacecraft alone from its initial conditions at the "
                "fleet's time, the others untouched.",
        .args = {{"SCENARIO", CL_K_FILE, CL_OPTIONAL, 0, 0}},
        .nargs = 1,
        .instructor = true,
    },
    {
        .word = "start",
        .verb = CL_START,
        .synopsis = "start",
        .summary = "start the simulation after init",
        .help = "Starts simulation time and telemetry transmission from the initial state "
                "that 'init' set up, at the current speed.",
        .instructor = true,
    },
    {
        .word = "pause",
        .verb = CL_PAUSE,
        .synopsis = "pause",
        .summary = "stop simulation time and telemetry transmission",
        .help = "Freezes simulation time: no model steps, no telemetry frames. The state is "
                "kept; 'continue' resumes from it.",
        .instructor = true,
    },
    {
        .word = "continue",
        .verb = CL_CONTINUE,
        .synopsis = "continue",
        .summary = "resume a paused simulation",
        .help = "Resumes simulation time and telemetry transmission after 'pause', at the "
                "current speed.",
        .instructor = true,
    },
    {
        .word = "speed",
        .verb = CL_SPEED,
        .synopsis = "speed FACTOR|max",
        .summary = "set the speed: a factor of real time, or as fast as possible",
        .help = "Sets simulation speed to FACTOR times real time (0.1 to 100; 1 is real "
                "time), or to 'max': as fast as the computer allows. Speed can be changed "
                "while running or paused.",
        .args = {{"FACTOR|max", CL_K_SPEED, 0, 0.1, 100}},
        .nargs = 1,
        .instructor = true,
    },
    {
        .word = "shutdown",
        .verb = CL_SHUTDOWN,
        .synopsis = "shutdown",
        .summary = "stop the simulator program",
        .help = "Stops the simulation, flushes the event log, tells every client '* bye "
                "shutdown' and ends the artss program.",
        .instructor = true,
    },
    {
        .word = "list",
        .verb = CL_LIST,
        .synopsis = "list [PATTERN]",
        .summary = "list data-pool entries with their units",
        .help = "Lists the data-pool entries whose names match PATTERN (shell-style: * any "
                "characters, ? one character, [...] a set; all entries when left out), one a "
                "line, with unit and owner.",
        .args = {{"PATTERN", CL_K_PATTERN, CL_OPTIONAL, 0, 0}},
        .nargs = 1,
    },
    {
        .word = "get",
        .verb = CL_GET,
        .synopsis = "get NAME...",
        .summary = "show the current value of data-pool entries",
        .help = "Shows, one a line, the value each NAME reports (the forced value while "
                "telemetry modification is on), its unit, its simulation time and validity.",
        .args = {{"NAME", CL_K_NAME, CL_REPEAT, 0, 0}},
        .nargs = 1,
    },
    {
        .word = "watch",
        .verb = CL_WATCH,
        .synopsis = "watch NAME... [--every SECONDS]",
        .summary = "report values periodically, as '* watch' lines",
        .help = "Adds the NAMEs to this connection's watch list: every SECONDS of wall-clock "
                "time (default 1, from 0.1 to 3600) the server sends one asynchronous line "
                "'* watch <utc> NAME=<value> <unit> ...' with all watched entries. A new "
                "--every applies to the whole list. Watches end with 'unwatch' or when the "
                "connection closes. In a fleet, NAME:ENTRY (or 'sc NAME' first) watches "
                "spacecraft NAME's entry.",
        .args = {{"NAME", CL_K_NAME, CL_REPEAT, 0, 0}},
        .nargs = 1,
        .opts = {{"every", CL_K_NUMBER, "SECONDS", 0.1, 3600}},
        .nopts = 1,
    },
    {
        .word = "unwatch",
        .verb = CL_UNWATCH,
        .synopsis = "unwatch [NAME...]",
        .summary = "stop watching entries (all when none is named)",
        .help = "Removes the NAMEs from this connection's watch list, or empties the list "
                "when no NAME is given.",
        .args = {{"NAME", CL_K_NAME, CL_OPTIONAL | CL_REPEAT, 0, 0}},
        .nargs = 1,
    },
    {
        .word = "set",
        .verb = CL_SET,
        .synopsis = "set NAME VALUE",
        .summary = "force the value telemetry reports for an entry",
        .help = "Telemetry modification: from now on telemetry frames and displays report "
                "VALUE (engineering units) for NAME, while the models keep computing and "
                "using the true value. Stays until 'release'.",
        .args = {{"NAME", CL_K_NAME, 0, 0, 0}, {"VALUE", CL_K_NUMBER, 0, 0, 0}},
        .nargs = 2,
        .instructor = true,
    },
    {
        .word = "release",
        .verb = CL_RELEASE,
        .synopsis = "release NAME|--all",
        .summary = "end telemetry modification of one entry or of all",
        .help = "Ends the telemetry modification of NAME (or of every forced entry with "
                "--all): telemetry reports the true value again.",
        .args = {{"NAME", CL_K_NAME, CL_OPTIONAL, 0, 0}},
        .nargs = 1,
        .opts = {{"all", CL_K_WORD, NULL, 0, 0}},
        .nopts = 1,
        .alt_opt = "all",
        .instructor = true,
    },
    {
        .word = "log",
        .verb = CL_LOG,
        .synopsis = "log [--last N] [--severity S]",
        .summary = "show the latest event-log entries",
        .help = "Shows the last N entries of the event log (default 20, at most 4096), oldest "
                "first, keeping only those of severity S or worse (S is debug, info, warning "
                "or error; default debug, i.e. all).",
        .opts = {{"last", CL_K_COUNT, "N", 1, 4096}, {"severity", CL_K_SEVERITY, "S", 0, 0}},
        .nopts = 2,
    },
    {
        .word = "help",
        .verb = CL_HELP,
        .synopsis = "help [COMMAND]",
        .summary = "list the commands, or explain one",
        .help = "Without COMMAND: one line per command with its synopsis and summary. With "
                "COMMAND: its synopsis, what it does and its options.",
        .args = {{"COMMAND", CL_K_VERB, CL_OPTIONAL, 0, 0}},
        .nargs = 1,
    },
    {
        .word = "tc",
        .verb = CL_TC,
        .synopsis = "tc MNEMONIC [VALUE]",
        .summary = "send a telecommand, as the ground would over the TC link",
        .help = "Builds the CCSDS telecommand packet of MNEMONIC from the spacecraft's "
                "telecommand database and hands it to the same decoder as packets from the TC "
                "link: it is validated (data word range or state, arming of critical commands, "
                "simulator running), counted, and executed on the next 250 ms subsystem tick. "
                "VALUE is a state name or a number in the command's engineering unit; for "
                "TC_ARM it is the mnemonic of the critical command to arm. The reply names the "
                "opcode and data word, or the reject reason.",
        .args = {{"MNEMONIC", CL_K_WORD, 0, 0, 0}, {"VALUE", CL_K_WORD, CL_OPTIONAL, 0, 0}},
        .nargs = 2,
    },
    {
        .word = "dwell",
        .verb = CL_DWELL,
        .synopsis = "dwell PARAM...|off",
        .summary = "telemeter parameters every 0.25 s (dwell mode), or stop",
        .help = "Selects up to four telemetry parameters (names of the telemetry database, "
                "e.g. FDM_ROLL) and puts the telemetry formatter in dwell mode: a dwell packet "
                "with their raw values every 0.25 s beside the 2 s minor frames. 'dwell off' "
                "clears the selection and returns to normal mode. The same as the TM_DWELL_ON "
                "and TM_DWELL_OFF telecommands, but an instructor action: it does not count as a "
                "telecommand.",
        .args = {{"PARAM", CL_K_WORD, CL_REPEAT, 0, 0}},
        .nargs = 1,
        .instructor = true,
    },
    {
        .word = "event",
        .verb = CL_EVENT,
        .synopsis = "event load|list|abort [FILE]",
        .summary = "run an event file, show its progress, or abort it",
        .help = "'event load FILE' reads and checks the whole event file FILE (time-tagged "
                "commands, waits and expectations; see docs/event-files.md) and starts it at "
                "the current simulation time: a malformed file is refused, naming file, line "
                "and reason, and nothing runs. 'event list' shows every line of the running or "
                "last file with its result; 'event abort' stops it. Loading a file aborts the "
                "one running.",
        .args = {{"load|list|abort", CL_K_WORD, 0, 0, 0}, {"FILE", CL_K_FILE, CL_OPTIONAL, 0, 0}},
        .nargs = 2,
        .instructor = true,
    },
    {
        .word = "anomaly",
        .verb = CL_ANOMALY,
        .synopsis = "anomaly list|inject|clear [NAME] [PARAM=VALUE...]",
        .summary = "list, inject or clear the failure modes of the models",
        .help = "'anomaly list' shows every anomaly the models declare: qualified name "
                "(model.name), model, parameters with default and range, description. "
                "'anomaly inject NAME [PARAM=VALUE...]' starts one (NAME alone when it is "
                "unique, else model.name; parameters left out take their defaults); injecting "
                "an active anomaly again changes its parameters. 'anomaly clear NAME' ends it. "
                "Active anomalies appear in 'status' and the log, and are saved with 'save'.",
        .args = {{"list|inject|clear", CL_K_WORD, 0, 0, 0},
                 {"NAME", CL_K_WORD, CL_OPTIONAL, 0, 0},
                 {"PARAM=VALUE", CL_K_WORD, CL_OPTIONAL | CL_REPEAT, 0, 0}},
        .nargs = 3,
        .instructor = true,
    },
    {
        .word = "save",
        .verb = CL_SAVE,
        .synopsis = "save FILE [--fleet]",
        .summary = "save the whole simulation state to a snapshot file",
        .help = "Writes the whole simulation state (model states with their random "
                "generators, the data pool with forced telemetry, simulation time and "
                "counters, TM/TC service state, active anomalies) to FILE, atomically: a crash "
                "leaves the old file or the new one, never half a file. The file names its "
                "format version, spacecraft and a layout fingerprint and carries a checksum. "
                "In a fleet it saves the addressed spacecraft; --fleet saves every spacecraft "
                "of the fleet in one file, which 'restore' takes back whole.",
        .args = {{"FILE", CL_K_FILE, 0, 0, 0}},
        .nargs = 1,
        .opts = {{"fleet", CL_K_WORD, NULL, 0, 0}},
        .nopts = 1,
        .instructor = true,
    },
    {
        .word = "restore",
        .verb = CL_RESTORE,
        .synopsis = "restore FILE",
        .summary = "set the simulation to the state of a snapshot file",
        .help = "Reads FILE (written by 'save') and, only when it is a complete snapshot of "
                "this spacecraft with this build's state layout and its checksum matches, "
                "replaces the simulation state with it; otherwise the running simulation is "
                "untouched and the reply says why. The run state (running or paused) and the "
                "speed stay as they are.",
        .args = {{"FILE", CL_K_FILE, 0, 0, 0}},
        .nargs = 1,
        .instructor = true,
    },
    {
        .word = "record",
        .verb = CL_RECORD,
        .synopsis = "record start|stop [PATTERN...] [--profile NAME] [--file FILE]",
        .summary = "record pool entries, telemetry and the log into an SQLite file",
        .help = "'record start' records what the recording profile NAME (default: 'default', "
                "data/spacecraft/SC/recording/NAME.yaml) asks, or, with PATTERNs, the matching "
                "pool entries every time they are written; plus every telemetry packet and the "
                "event log, into a new SQLite database. Nothing the profile asks for is ever "
                "dropped: when the writer falls behind, the simulation waits for it. A kill -9 "
                "loses nothing that 'artss recover FILE' cannot bring back. 'record stop' ends "
                "the recording. 'artss export FILE' turns a recording into CSV, a CCSDS packet "
                "file or pcapng; 'artss replay FILE' serves its telemetry again. In a fleet, "
                "'NAME: record start' records spacecraft NAME; without a spacecraft, every "
                "spacecraft is recorded, each into FILE with '-NAME' before its extension.",
        .args = {{"start|stop", CL_K_WORD, 0, 0, 0},
                 {"PATTERN", CL_K_PATTERN, CL_OPTIONAL | CL_REPEAT, 0, 0}},
        .nargs = 2,
        .opts = {{"file", CL_K_FILE, "FILE", 0, 0}, {"profile", CL_K_WORD, "NAME", 0, 0}},
        .nopts = 2,
        .instructor = true,
    },
    {
        .word = "sc",
        .verb = CL_SC,
        .synopsis = "sc [NAME]",
        .summary = "choose the spacecraft of a fleet this connection's commands address",
        .help = "With NAME, makes spacecraft NAME of the fleet the current one for this "
                "connection: later commands without a spacecraft prefix act on it. Without "
                "NAME, lists the fleet ('sc NAME spacecraft TYPE' lines, the current one marked "
                "'current'). One command can also address a spacecraft itself: a line prefix "
                "'NAME: command ...', or pool names written NAME:ENTRY (see docs/fleet.md).",
        .args = {{"NAME", CL_K_WORD, CL_OPTIONAL, 0, 0}},
        .nargs = 1,
    },
};

#define NGRAMMAR ((int)(sizeof(grammar) / sizeof(grammar[0])))

const struct cl_verbspec *cl_grammar(int *count)
{
    *count = NGRAMMAR;
    return grammar;
}

const struct cl_verbspec *cl_lookup(const char *word)
{
    for (int i = 0; i < NGRAMMAR; i++) {
        if (strcasecmp(word, grammar[i].word) == 0)
            return &grammar[i];
    }
    return NULL;
}

const char *cl_verb_word(enum cl_verb v)
{
    for (int i = 0; i < NGRAMMAR; i++) {
        if (grammar[i].verb == v)
            return grammar[i].word;
    }
    return "?";
}
