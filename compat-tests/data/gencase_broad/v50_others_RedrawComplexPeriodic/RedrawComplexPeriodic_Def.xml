<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase4 v4.0.055 (10-11-2017)" date="10-11-2017 17:34:21">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <cflnumber value="0.2" comment="Coefficient to multiply Dt" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="30" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.0" comment="Coefficient to calculate the smoothing length (H=coefficient*sqrt(3*dp^2) in 3D)" />
            <gamma value="7" comment="Politropic constant for water used in the state equation" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m3" />
        </constantsdef>
        <mkconfig boundcount="220" fluidcount="8">
            <mkorientfluid mk="0" orient="Xyz" />
        </mkconfig>
        <geometry>
            <definition dp="0.1" units_comment="metres (m)">
                <pointmin x="0" y="0" z="0" />
                <pointmax x="36" y="0" z="13" />
            </definition>
            <commands>
                <list name="CharH" printcall="true">
                    <drawline>
                        <point x="0" y="0" z="0" />
                        <point x="0" y="0" z="8" />
                    </drawline>
                    <drawline>
                        <point x="4" y="0" z="0" />
                        <point x="4" y="0" z="8" />
                    </drawline>
                    <drawline>
                        <point x="-0.2" y="0" z="4" />
                        <point x="4.2" y="0" z="4" />
                    </drawline>
                </list>
                <list name="CharE" printcall="true">
                    <drawline>
                        <point x="0" y="0" z="0" />
                        <point x="0" y="0" z="8" />
                    </drawline>
                    <drawline>
                        <point x="-0.2" y="0" z="0" />
                        <point x="4.2" y="0" z="0" />
                    </drawline>
                    <drawline>
                        <point x="-0.2" y="0" z="4" />
                        <point x="3.5" y="0" z="4" />
                    </drawline>
                    <drawline>
                        <point x="-0.2" y="0" z="8" />
                        <point x="4.2" y="0" z="8" />
                    </drawline>
                </list>
                <list name="CharL" printcall="true">
                    <drawline>
                        <point x="0" y="0" z="0" />
                        <point x="0" y="0" z="8" />
                    </drawline>
                    <drawline>
                        <point x="-0.2" y="0" z="0" />
                        <point x="4.2" y="0" z="0" />
                    </drawline>
                </list>
                <list name="CharO" printcall="true">
                    <drawlines>
                        <point x="0.5" y="0" z="0" />
                        <point x="3.5" y="0" z="0" />
                        <point x="4.0" y="0" z="0.5" />
                        <point x="4.0" y="0" z="7.5" />
                        <point x="3.5" y="0" z="8" />
                        <point x="0.5" y="0" z="8" />
                        <point x="0.0" y="0" z="7.5" />
                        <point x="0.0" y="0" z="0.5" />
                        <point x="0.5" y="0" z="0.0" />
                    </drawlines>
                </list>
                <list name="CharSim" printcall="true">
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.4" y="-1" z="2.6" />
                        <size x="0.8" y="2" z="4.5" />
                    </drawbox>
                    <drawcylinder radius="0.5" mask="0">
                        <point x="0.8" y="-1" z="1.1" />
                        <point x="0.8" y="1" z="1.1" />
                    </drawcylinder>
                </list>
                <mainlist>
                    <setshapemode>real | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <!-- Draws all cells with mkfluid=0 -->
                    <setmkbound mk="0" />
                    <redraw />
                    <cellsout file="test_00" />
                    <!-- Draws H with mkfluid=0 -->
                    <move x="2.5" y="0" z="2" />
                    <setmkfluid mk="0" />
                    <runlist name="CharH" />
                    <cellsout file="test_01" />
                    <!-- Draws E with mkfluid=1 -->
                    <move x="6.7" y="0" z="0" />
                    <setmkfluid mk="1" />
                    <runlist name="CharE" />
                    <cellsout file="test_02" />
                    <!-- Draws L with mkfluid=2 -->
                    <move x="6.3" y="0" z="0" />
                    <setmkfluid mk="2" />
                    <runlist name="CharL" />
                    <cellsout file="test_03" />
                    <!-- Draws L with mkfluid=3 -->
                    <move x="6.0" y="0" z="0" />
                    <setmkfluid mk="3" />
                    <runlist name="CharL" />
                    <cellsout file="test_04" />
                    <!-- Draws O with mkfluid=4 -->
                    <move x="6.0" y="0" z="0" />
                    <setmkfluid mk="4" />
                    <runlist name="CharO" />
                    <cellsout file="test_05" />
                    <!-- Draws ! with mkfluid=5 -->
                    <move x="6.0" y="0" z="0" />
                    <setmkfluid mk="5" />
                    <runlist name="CharSim" />
                    <cellsout file="test_06" />
                    <!-- Redraws mkfluid=0 with mkfluid=5 -->
                    <redraw mkfluid="0" />
                    <cellsout file="test_07" />
                    <!-- Redraws ! with mkfluid=0 -->
                    <matrixreset />
                    <setmkfluid mk="0" />
                    <redrawbox mkfluid="5">
                        <point x="32" y="-1" z="0" />
                        <size x="4" y="2" z="10" />
                    </redrawbox>
                    <cellsout file="test_08" />
                    <!-- Redraws border of letters -->
                    <setmkfluid mk="5" />
                    <redrawnear times="7" targettp="bound" targetmk="0" bordertp="fluid" bordermk="5" />
                    <cellsout file="test_09" />
                    <setmkfluid mk="1" />
                    <redrawnear times="5" targettp="bound" targetmk="0" bordertp="fluid" bordermk="1" />
                    <cellsout file="test_10" />
                    <setmkfluid mk="2" />
                    <redrawnear times="3" targettp="bound" targetmk="0" bordertp="fluid" bordermk="2" />
                    <cellsout file="test_11" />
                    <setmkfluid mk="3" />
                    <redrawnear times="1" targettp="bound" targetmk="0" bordertp="fluid" bordermk="3" />
                    <cellsout file="test_12" />
                    <!-- Redraws border of letters with mkvoid -->
                    <setmkvoid />
                    <redrawnear times="1" targettp="bound" targetmk="0" bordertp="fluid" />
                    <cellsout file="test_13" />
                    <redrawnearbox times="2" targettp="bound" targetmk="0" bordertp="void">
                        <point x="0" y="-1" z="0" />
                        <size x="42" y="2" z="13" />
                    </redrawnearbox>
                    <cellsout file="test_14" />
                    <!-- Redraws to fluid -->
					<setmkfluid mk="7" />
					<redraw mkfluid="5" />
					<setmkfluid mk="6" />
					<redraw mkfluid="4" />
					<setmkfluid mk="5" />
					<redraw mkfluid="3" />
					<setmkfluid mk="4" />
					<redraw mkfluid="2" />
					<setmkfluid mk="3" />
					<redraw mkfluid="1" />
					<setmkfluid mk="2" />
					<redraw mkfluid="0" />
					<setmkfluid mk="1" />
					<redraw mkbound="0" />
					<setmkfluid mk="0" />
                    <redrawnear times="2" targettp="void" bordertp="fluid" />
                    <cellsout file="test_15" />
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <parameters>
            <parameter key="PosDouble" value="1" comment="Precision in particle interaction 0:Simple, 1:Double, 2:Uses and saves double (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.01" comment="Viscosity value" units_comment="m2/s" />
            <parameter key="ViscoBoundFactor" value="0" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="1" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
			<parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-2" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="0" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="1" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="1.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtemin*h/speedsound (default=0.05)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtFixed" value="0" comment="Fixed Dt value. Use 0 to disable (default=disabled)" units_comment="seconds" />
            <parameter key="DtFixedFile" value="NONE" comment="Dt values are loaded from file. Use NONE to disable (default=disabled)" units_comment="milliseconds (ms)" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="5" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.01" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="Allowed %/100 of fluid particles out the domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m3" />
            <parameter key="XZPeriodic" value="0" comment="Periodic BC in axes X and Y" units_comment="metres (m)" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimun and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default" />
            </simulationdomain>
        </parameters>
        <particles np="40546" nb="33074" nbf="33074" mkboundfirst="9" mkfluidfirst="1">
            <_summary>
                <fixed count="33074" id="0-33073" mkcount="1" mkvalues="9" />
                <fluid count="7472" id="33074-40545" mkcount="6" mkvalues="1-6" />
            </_summary>
            <fixed mkbound="0" mk="9" begin="0" count="33074" />
            <fluid mkfluid="0" mk="1" begin="33074" count="293" />
            <fluid mkfluid="1" mk="2" begin="33367" count="2376" />
            <fluid mkfluid="2" mk="3" begin="35743" count="917" />
            <fluid mkfluid="3" mk="4" begin="36660" count="381" />
            <fluid mkfluid="4" mk="5" begin="37041" count="220" />
            <fluid mkfluid="5" mk="6" begin="37261" count="3285" />
        </particles>
        <constants>
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.1" units_comment="metres (m)" />
            <h value="1.6970562748E-001" units_comment="metres (m)" />
            <b value="1.0090285714E+006" units_comment="Pascal (Pa)" />
            <massbound value="1.0000000000E+001" units_comment="kg" />
            <massfluid value="1.0000000000E+001" units_comment="kg" />
        </constants>
        <motion />
    </execution>
</case>
