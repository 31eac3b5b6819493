"""The paper's SUMO side: the network and signal program (`scenario`), seeded background demand
(`demand`), the MDP (`env`), and the IDM and GLOSA controllers."""
