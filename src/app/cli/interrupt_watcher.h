// How the natgrad program ends on SIGINT, SIGTERM, SIGHUP and the other signals that end a
// process by default (SIGQUIT, SIGPIPE, SIGUSR1, SIGUSR2, the timers' and limits'): at once (within
// milliseconds, whatever the computation is doing), after killing its child processes and removing
// its temporary files (natgrad/io/interrupt_cleanup.h), with exit status 128 + the signal. An old
// report or output file is left as it was.
#ifndef NATGRAD_APP_CLI_INTERRUPT_WATCHER_H_
#define NATGRAD_APP_CLI_INTERRUPT_WATCHER_H_

namespace natgrad::app::cli {

// Installs handlers for these signals that hand them to a watcher thread, which does the
// above. A signal but SIGTERM that the parent set to be ignored (nohup) stays ignored.
void WatchForInterrupts();

}  // namespace natgrad::app::cli

#endif  // NATGRAD_APP_CLI_INTERRUPT_WATCHER_H_
