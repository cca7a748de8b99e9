# buckled — the HTTP/JSON daemon (issue 4).  Placeholder until it lands.
