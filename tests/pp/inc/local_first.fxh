float local_wins;
