from karel_nlu.cli import main

raise SystemExit(main())
