<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:01">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.0" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="230" fluidcount="9">
            <mkorientfluid mk="0" orient="Xyz" />
        </mkconfig>
        <geometry>
            <definition dp="0.01">
                <pointmin x="0" y="0" z="0" />
                <pointmax x="1" y="1" z="1" />
            </definition>
            <commands>
                <list name="hour">
                    <drawbox>
                        <boxfill>all</boxfill>
                        <point x="0.495" y="0.96" z="0.02" />
                        <size x="0.01" y="0.03" z="0.005" />
                    </drawbox>
                    <rotateline ang="30">
                        <point x="0.5" y="0.5" z="0" />
                        <point x="0.5" y="0.5" z="1" />
                    </rotateline>
                </list>
                <mainlist>
                    <setshapemode>real | bound</setshapemode>
                    <setdrawmode mode="face" />
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>all</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="1" y="1" z="0.02" />
                    </drawbox>
                    <setmkbound mk="1" />
                    <runlist name="hour" />
                    <runlist name="hour" />
                    <runlist name="hour" />
                    <runlist name="hour" />
                    <runlist name="hour" />
                    <runlist name="hour" />
                    <runlist name="hour" />
                    <runlist name="hour" />
                    <runlist name="hour" />
                    <runlist name="hour" />
                    <runlist name="hour" />
                    <runlist name="hour" />
                    <matrixreset />
                    <setmkbound mk="2" />
                    <drawbox cmt="central">
                        <boxfill>all</boxfill>
                        <point x="0.4975" y="0.4975" z="0" />
                        <size x="0.005" y="0.005" z="0.062" />
                    </drawbox>
                    <setmkbound mk="3" />
                    <drawpyramid cmt="hours">
                        <point x="0.5" y="0.5" z="0.06" />
                        <point x="0.47" y="0.47" z="0.035" />
                        <point x="0.53" y="0.47" z="0.035" />
                        <point x="0.5" y="0.75" z="0.035" />
                    </drawpyramid>
                    <setmkbound mk="4" />
                    <drawprism cmt="minutes">
                        <point x="0.47" y="0.47" z="0.02" />
                        <point x="0.53" y="0.47" z="0.02" />
                        <point x="0.5" y="0.94" z="0.02" />
                        <point x="0.47" y="0.47" z="0.03" />
                        <point x="0.53" y="0.47" z="0.03" />
                        <point x="0.5" y="0.94" z="0.03" />
                    </drawprism>
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="3">
                <begin mov="1" start="0" />
                <mvrot id="1" duration="1000" anglesunits="degrees">
                    <vel ang="20" units_comment="degrees/s" />
                    <axisp1 x="0.5" y="0.5" z="0" />
                    <axisp2 x="0.5" y="0.5" z="1" />
                </mvrot>
            </objreal>
            <objreal ref="4">
                <begin mov="1" start="0" />
                <mvrot id="1" duration="1000" anglesunits="degrees">
                    <vel ang="240" units_comment="degrees/s" />
                    <axisp1 x="0.5" y="0.5" z="0" />
                    <axisp2 x="0.5" y="0.5" z="1" />
                </mvrot>
            </objreal>
        </motion>
    </casedef>
    <execution>
        <parameters>
            <parameter key="TimeMax" value="17" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.05" comment="Time out data" units_comment="seconds" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default" />
            </simulationdomain>
        </parameters>
        <particles np="20689" nb="20689" nbf="20077" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="0" y="0" z="0" />
                    <posmax x="0.99" y="0.99" z="0.06" />
                </positions>
                <fixed count="20077" id="0-20076" mkcount="3" mkvalues="10-12" />
                <moving count="612" id="20077-20688" mkcount="2" mkvalues="13-14" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="19916" />
            <fixed mkbound="1" mk="11" begin="19916" count="160" />
            <fixed mkbound="2" mk="12" begin="20076" count="1" />
            <moving mkbound="3" mk="13" begin="20077" count="208" refmotion="0" />
            <moving mkbound="4" mk="14" begin="20285" count="404" refmotion="1" />
        </particles>
        <constants>
            <data2d value="false" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.01" units_comment="metres (m)" />
            <h value="0.017320508076" units_comment="metres (m)" />
            <b value="0" units_comment="Pascal (Pa)" />
            <massbound value="0.001" units_comment="kg" />
            <massfluid value="0.001" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion>
            <objreal ref="0">
                <begin mov="1" start="0" />
                <mvrot id="1" duration="1000" anglesunits="degrees">
                    <vel ang="20" units_comment="degrees/s" />
                    <axisp1 x="0.5" y="0.5" z="0" />
                    <axisp2 x="0.5" y="0.5" z="1" />
                </mvrot>
            </objreal>
            <objreal ref="1">
                <begin mov="1" start="0" />
                <mvrot id="1" duration="1000" anglesunits="degrees">
                    <vel ang="240" units_comment="degrees/s" />
                    <axisp1 x="0.5" y="0.5" z="0" />
                    <axisp2 x="0.5" y="0.5" z="1" />
                </mvrot>
            </objreal>
        </motion>
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="Motion05__Actual.vtk" mk="10-14" mkbound="0-4" />
        </vtkout>
    </execution>
</case>
