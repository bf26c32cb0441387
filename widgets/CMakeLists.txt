# Qt widgets over the engine (filled in by the studio issue).
