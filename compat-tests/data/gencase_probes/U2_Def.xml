<?xml version="1.0" encoding="UTF-8" ?>
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" />
            <rhop0 value="1000" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="20" />
            <speedsound value="0" auto="true" />
            <coefh value="1.0" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.05">
                <pointref x="0" y="0" z="0" />
                <pointmin x="-0.5" y="0" z="-0.5" />
                <pointmax x="1.5" y="0" z="1" />
            </definition>
            <commands>
                <list name="GeometryForNormals">
                    <setactive drawpoints="0" drawshapes="1" />
                    <setshapemode>actual | bound</setshapemode>
                    <setmkbound mk="0" />
                    <drawextrude closed="false">
                        <point x="0.8" y="-1" z="0.325" />
                        <point x="0.2" y="-1" z="0.325" />
                        <extrude x="0" y="2" z="0" />
                    </drawextrude>
                    <shapeout file="hdp" />
                    <resetdraw />
                    <setactive drawpoints="1" drawshapes="0" />
                </list>
                <mainlist>
                    <setdrawmode mode="face" />
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="-1" z="0" />
                        <size x="1" y="2" z="0.3" />
                    </drawbox>
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="-1" z="0.35" />
                        <size x="1" y="2" z="0.2" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <parameters>
            <parameter key="Boundary" value="2" />
            <parameter key="TimeMax" value="0.001" />
            <parameter key="TimeOut" value="0.001" />
        </parameters>
    </execution>
</case>
