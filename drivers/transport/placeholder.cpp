// Placeholder so navtransport configures until its first transport lands.
