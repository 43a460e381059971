<case><execution><parameters><simulationdomain><posmin x="default﻿+50%" y="default" z="default"/><posmax x="default" y="default" z="default"/></simulationdomain></parameters></execution></case>
