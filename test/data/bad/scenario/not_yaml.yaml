grid: ["..."
agents: {[
