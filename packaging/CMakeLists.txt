# CPack packaging (filled in by the packaging issue).
