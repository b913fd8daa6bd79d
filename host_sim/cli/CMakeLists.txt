# placeholder, filled by the part's own work
